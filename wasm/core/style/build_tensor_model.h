// The multi-factor tensor model (dissertation 4.3, eq. 4.1): the normalised segments arranged as a
// position × people × task tensor, its HOSVD, and the per-marker projectors that recognition uses.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/style/complete_tensor.h"
#include "core/style/hosvd.h"
#include "core/style/style_types.h"

namespace keypose {

struct TensorModelOptions {
  HosvdOptions hosvd;  // truncation ranks of the position, people and task modes (0: full)
  // Singular values below this share of the largest are treated as zero when a marker's basis block is
  // pseudo-inverted (Eigen's CompleteOrthogonalDecomposition threshold).
  double pseudo_inverse_threshold = 1e-8;
  // A corpus where not every person danced every task: the missing cells are completed by alternating least
  // squares over the cells that exist (complete_tensor, with these options) before the HOSVD; false refuses
  // such a corpus as the method's complete tensor requires.
  bool complete_missing = true;
  TensorCompletionOptions completion;
};

// samples: one per (person, task), every vector of the same length frames·99. People and tasks are ordered
// by first appearance. For each recognition mode q (people, task) and each index j of the other mode, the
// basis B = Q ×1 S_position ×(other) S_other gives B_j (#positions by rank_q); its rows of marker i are
// pseudo-inverted into ModeSubspace::projectors[j·33 + i].
// kEmptyInput without samples; kInvalidArgument for an empty label, vectors of different or wrong lengths,
// non-finite values, or two samples of one cell. A (person, task) cell without a sample is completed
// (TensorModel::filled_cells counts them, TensorModel::observed marks the recorded ones) or, with
// complete_missing false, kNotEnoughData (the message names it); complete_tensor's errors otherwise.
Result<TensorModel> build_tensor_model(const std::vector<StyleSample>& samples,
                                       const TensorModelOptions& options = {});

}  // namespace keypose
