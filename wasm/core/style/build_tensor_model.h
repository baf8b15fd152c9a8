// The multi-factor tensor model (dissertation 4.3, eq. 4.1): the normalised segments arranged as a
// position × people × task tensor, its HOSVD, and the per-marker projectors that recognition uses.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/style/hosvd.h"
#include "core/style/style_types.h"

namespace keypose {

struct TensorModelOptions {
  HosvdOptions hosvd;  // truncation ranks of the position, people and task modes (0: full)
  // Singular values below this share of the largest are treated as zero when a marker's basis block is
  // pseudo-inverted (Eigen's CompleteOrthogonalDecomposition threshold).
  double pseudo_inverse_threshold = 1e-8;
};

// samples: one per (person, task), every vector of the same length frames·99. People and tasks are ordered
// by first appearance. For each recognition mode q (people, task) and each index j of the other mode, the
// basis B = Q ×1 S_position ×(other) S_other gives B_j (#positions by rank_q); its rows of marker i are
// pseudo-inverted into ModeSubspace::projectors[j·33 + i].
// kEmptyInput without samples; kInvalidArgument for an empty label, vectors of different or wrong lengths,
// non-finite values, or two samples of one cell; kNotEnoughData when a (person, task) cell has no sample
// (the message names it).
Result<TensorModel> build_tensor_model(const std::vector<StyleSample>& samples,
                                       const TensorModelOptions& options = {});

}  // namespace keypose
