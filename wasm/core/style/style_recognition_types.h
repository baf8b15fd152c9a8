// The style experiment as plain data (dissertation 4.4-4.5): the performers' takes, their task segments with
// the role each plays, the options, and per recognition mode what every segment was recognised as, with the
// confusion counts, the accuracy and the nearest-neighbour baseline. recognize_takes and recognize_segments
// take and return these; the CLI, the binding, the tests and the bench read them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/style/build_tensor_model.h"
#include "core/style/recognize_known.h"
#include "core/style/segment_tasks.h"
#include "core/style/style_types.h"
#include "core/style/style_vector.h"
#include "core/style/trained_variation.h"
#include "core/types.h"

namespace keypose {

// One performer's take with its keyposes.
struct StyleTake {
  MatrixRX positions;               // prepared body motion: #frames by 3·33, metres
  std::vector<int> keypose_frames;  // increasing
  std::string person;               // empty: a probe-only take (never trained on, no truth)
};

// What a segment is for: it builds the tensor (eq. 4.1), sets the trained values F_k of alien recognition
// (eq. 4.4), or is only recognised (and, with a truth, counted).
enum class SegmentRole { kTrain, kValidation, kProbe };

inline const char* segment_role_name(SegmentRole role) {
  return role == SegmentRole::kTrain ? "train" : role == SegmentRole::kValidation ? "validation" : "probe";
}

struct StyleSegment {
  int take = 0;       // the take it was cut from (an index into the takes), or the caller's own number
  TaskSegment range;  // frames (both included), place in the cycle, cycle
  std::string task;   // its task label: "T1", "T2", … (range.task + 1) for a cut take; empty when unknown
  std::optional<std::string> person;  // none: never trained on, and no truth in either mode
  // Whether `task` is the truth: not for a probe-only take, whose cycle is counted from its own first
  // keypose.
  bool task_is_truth = true;
  SegmentRole role = SegmentRole::kProbe;
  Eigen::VectorXd vector;  // its style_vector: frames·99 values

  std::optional<std::string> truth(StyleMode mode) const {
    if (mode == kPeopleMode) return person;
    return task_is_truth && !task.empty() ? std::optional<std::string>(task) : std::nullopt;
  }
};

// Every choice of the experiment, with the method's values as defaults. The only place they are set: the
// CLI and the binding change a member only when the user gives it.
struct StyleOptions {
  // Cutting the takes (cut_style_segments).
  SegmentTaskOptions segmentation;  // period: segments per cycle, 0 finds it (lowdim/find_cycle)
  StyleVectorOptions vector;        // frames per segment after resampling

  // Roles (assign_segment_roles).
  int train_cycle = 0;  // 0-based: the first segment of each (person, task) cell in it trains
  // With alien: the cycle whose segments set F_k; none: the first cycle after train_cycle that a labelled
  // take has (wrapping).
  std::optional<int> validation_cycle;
  std::string leave_out_person, leave_out_task;  // kept out of the tensor and of F_k: probed as unseen

  // Recognition (recognize_segments).
  bool recognize_tasks = true, recognize_people = true;
  bool alien = false;  // alien components (4.4.2): a probe outside every trained range is declared new
  // The threshold share f of eqs 4.4-4.5 (ε_k = f·F_k, ε_Pr = f·F_Pr) per mode, as the method set them
  // (4.5.2): 0.12 for recognising the task of known and unknown people (Table 4.3); 0.05 for detecting a new
  // person (Table 4.2; Table 4.2 detects a new task with 0.05 as well).
  double task_threshold_share = 0.12;
  double person_threshold_share = 0.05;
  TrainedStatistic trained_statistic = TrainedStatistic::kMean;  // F_k: the mean (eq. 4.4) or the largest
  TensorModelOptions model;                                      // HOSVD truncation ranks (0: full)
  RecognitionOptions recognition;                                // subdomain metric, marker weights W

  double threshold_share(StyleMode mode) const {
    return mode == kPeopleMode ? person_threshold_share : task_threshold_share;
  }
};

// One segment recognised in one mode.
struct SegmentRecognition {
  std::optional<std::string> truth;  // StyleSegment::truth
  bool truth_in_model = false;       // the truth is one of the model's labels of the mode
  int predicted = -1;                // index into the mode's labels; -1: declared new (alien only)
  bool new_category = false;
  // Correct when the label predicted is the truth, or, for a truth the model has not seen, when it is
  // declared new (only alien recognition can); none without a truth.
  std::optional<bool> correct;
  KnownRecognition known;                 // scores (eq. 4.3) and variation per label
  std::optional<AlienRecognition> alien;  // with alien: the labels whose trained range admits it, ratios
  int nearest_neighbour = -1;             // the baseline's label (index into the mode's labels)
  bool nearest_neighbour_correct = false;
};

// Counts of the probes with a truth: row the truth, column the prediction.
struct Confusion {
  // The mode's labels, then "new" when alien is on or a probe's truth is not in the model: the row of
  // unseen truths and the column of probes declared new.
  std::vector<std::string> labels;
  std::vector<int> counts;  // labels² row-major
};

struct ModeRecognition {
  StyleMode mode = kTaskMode;
  std::vector<std::string> labels;           // model.labels(mode)
  double threshold_share = 0;                // f used with alien
  std::vector<double> trained;               // F_k per label (alien only, else empty)
  std::vector<SegmentRecognition> segments;  // one per segment, in segment order
  Confusion confusion;
  int probes = 0;  // segments with the probe role and a truth
  int correct = 0, nearest_neighbour_correct = 0;
  double milliseconds = 0;  // time spent recognising (known and alien; not the baseline)

  std::optional<double> accuracy() const {
    return probes ? std::optional<double>(static_cast<double>(correct) / probes) : std::nullopt;
  }
  std::optional<double> nearest_neighbour_accuracy() const {
    return probes ? std::optional<double>(static_cast<double>(nearest_neighbour_correct) / probes)
                  : std::nullopt;
  }
};

struct StyleRecognition {
  std::vector<StyleSegment> segments;  // with their roles
  TensorModel model;                   // built from the segments with the train role
  int validation_segments = 0;         // segments with the validation role
  int filled_cells = 0;  // (person, task) cells no training segment gave, completed (model.filled_cells)
  std::optional<ModeRecognition> task;    // when options.recognize_tasks
  std::optional<ModeRecognition> person;  // when options.recognize_people
  double recognition_ms = 0;              // mean time to recognise one segment in every mode recognised
};

}  // namespace keypose
