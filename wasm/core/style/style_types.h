// The data of style analysis (dissertation chapter 4): task segments, the third-order data tensor and its
// HOSVD, the multi-factor tensor model that recognition works on, and what recognition returns.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace keypose {

// A third-order tensor stored column-major: element (i, j, k) at i + I·(j + J·k), so the first index runs
// fastest and the mode-1 unfolding is the storage itself seen as an I by J·K matrix.
struct Tensor3 {
  std::array<int, 3> dims{0, 0, 0};  // I, J, K
  std::vector<double> values;        // I·J·K

  Tensor3() = default;
  Tensor3(int i, int j, int k) : dims{i, j, k}, values(static_cast<size_t>(i) * j * k, 0.0) {}
  double& operator()(int i, int j, int k) {
    return values[i + static_cast<size_t>(dims[0]) * (j + dims[1] * k)];
  }
  double operator()(int i, int j, int k) const {
    return values[i + static_cast<size_t>(dims[0]) * (j + dims[1] * k)];
  }
  size_t size() const { return values.size(); }
};

// P = Q ×1 S_1 ×2 S_2 ×3 S_3 (eq. 4.1): S_n are the leading left singular vectors of the mode-n unfolding
// (column-orthonormal, dims[n] by ranks[n]) and Q = P ×1 S_1ᵀ ×2 S_2ᵀ ×3 S_3ᵀ the core (ranks[0..2]).
struct Hosvd {
  Tensor3 core;
  std::array<Eigen::MatrixXd, 3> factors;
  std::array<Eigen::VectorXd, 3> singular_values;  // all singular values of each unfolding, decreasing
  std::array<int, 3> ranks{0, 0, 0};
};

// The tensor modes of the style model: position (the normalised, resampled segment as one vector), people,
// task.
enum StyleMode { kPositionMode = 0, kPeopleMode = 1, kTaskMode = 2 };

// One segment of a take between two keyposes; task = position in the repeating cycle, cycle = which
// repetition (0-based).
struct TaskSegment {
  int start_frame = 0;
  int end_frame = 0;  // the next keypose's frame, included in the segment
  int task = 0;
  int cycle = 0;
};

// A normalised segment resampled to the model's frame count: frames·3·33 values, frame-major
// (frame l, marker m, axis a at l·99 + 3·m + a), with its labels (empty when unknown).
struct StyleSample {
  Eigen::VectorXd vector;
  std::string person;
  std::string task;
};

// What a probe is projected with in one recognition mode q (people or task): for every index j of the other
// non-position mode and every marker i, the pseudo-inverse of B_{j,i}, the rows of marker i in the basis
// B = Q ×1 S_1 ×(other) S_other (all modes but q), so that c = B_{j,i}⁺ d_i is the probe's mode-q
// coefficient vector seen through marker i.
struct ModeSubspace {
  Eigen::MatrixXd cluster_coefficients;     // #clusters by rank: the rows of S_q, one per person or task
  std::vector<Eigen::MatrixXd> projectors;  // [j·33 + i]: rank by 3·frames
  std::vector<Eigen::MatrixXd> grams;       // [j·33 + i]: B_{j,i}ᵀ B_{j,i}, rank by rank
};

// The multi-factor tensor model of chapter 4 (eq. 4.1) built from one segment per person and task.
struct TensorModel {
  int frames_per_segment = 0;
  std::vector<std::string> people;  // the people mode's labels, in tensor order
  std::vector<std::string> tasks;   // the task mode's labels, in tensor order
  Tensor3 data;                     // P: frames·99 by #people by #tasks
  // Cell (j, k) at j + #people·k: recorded (true) or completed from the others (build_tensor_model).
  std::vector<bool> observed;
  int filled_cells = 0;  // cells that no sample gave, completed by complete_tensor
  Hosvd hosvd;
  ModeSubspace people_subspace;  // recognition of the person (flattened in people mode)
  ModeSubspace task_subspace;    // recognition of the task (flattened in task mode)
  const std::vector<std::string>& labels(StyleMode mode) const {
    return mode == kPeopleMode ? people : tasks;
  }
  const ModeSubspace& subspace(StyleMode mode) const {
    return mode == kPeopleMode ? people_subspace : task_subspace;
  }
};

// Recognition of a known component (4.4.1, eqs 4.2-4.3) for one probe in one mode.
struct KnownRecognition {
  int predicted = -1;                // index into model.labels(mode)
  std::vector<double> scores;        // per cluster: the weighted share of markers whose nearest cluster it is
  std::vector<double> variation;     // per cluster: the weighted mean of the markers' distances to it
  std::vector<int> nearest_cluster;  // per marker: k* of eq. 4.2
};

// Recognition of an alien component (4.4.2, eqs 4.4-4.5).
struct AlienRecognition {
  int predicted = -1;             // the accepted cluster with the least variation; -1 when new
  bool new_category = true;       // no trained range admits the probe
  std::vector<int> accepted;      // clusters whose range admits the probe, by increasing variation
  std::vector<double> variation;  // per cluster: the probe's F_Pr (weighted mean distance)
  std::vector<double> ratio;      // per cluster: variation / the trained value F_k
};

}  // namespace keypose
