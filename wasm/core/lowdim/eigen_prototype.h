// The eigen prototype (dissertation 3.3, eqs 3.4-3.7, 3.13-3.15): the mean pose and the principal directions
// of a set of poses (the keyposes of one cycle of several performers, or as many uniformly sampled poses).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/result.h"
#include "core/types.h"

namespace keypose {

enum class PrototypeApproach {
  kJoint = 1,    // approach 1: one PCA of the 3N-vectors (x, y, z of every marker together)
  kPerAxis = 2,  // approach 2: three PCAs of N-vectors, one for x, one for y, one for z, recombined
};

struct EigenPrototype {
  PrototypeApproach approach = PrototypeApproach::kJoint;
  Eigen::VectorXd mean;  // 3N: the mean pose (x, y, z per marker)
  // 3N by C, orthonormal columns in decreasing eigenvalue order. Approach 2: C = 3·P, columns [a·P, a·P + P)
  // are axis a's components (x, y, z), each non-zero only in that axis's rows 3i + a.
  Eigen::MatrixXd components;
  Eigen::VectorXd eigenvalues;  // C: squared singular values of the mean-subtracted pose matrix (same order)

  // The largest usable dimension K': C for approach 1, P (per axis) for approach 2.
  int max_dims() const {
    const int c = static_cast<int>(components.cols());
    return approach == PrototypeApproach::kJoint ? c : c / 3;
  }
  // The columns of `components` that K' = dims uses (approach 2: the first dims of each axis).
  std::vector<int> columns(int dims) const;
};

// poses: #poses by 3N (N markers; a pose per row). At least two poses. Components whose singular value is
// zero (beyond the rank) are kept so that max_dims() does not depend on the data; each component's sign is
// fixed so that its largest-magnitude entry is positive (deterministic across platforms).
Result<EigenPrototype> build_eigen_prototype(const MatrixRX& poses,
                                             PrototypeApproach approach = PrototypeApproach::kJoint);

// ρ (eq. 3.10) for K' = 1..max_dims(): the share of the total variance that the first K' components cover.
// Approach 2: the first K' of each axis over all three axes' variance. Non-decreasing, the last is 1 (0 when
// every pose is the same).
std::vector<double> explained_variance(const EigenPrototype& prototype);

// Approach 2 only (empty otherwise): ρ per axis, [axis][K' - 1].
std::vector<std::vector<double>> explained_variance_by_axis(const EigenPrototype& prototype);

}  // namespace keypose
