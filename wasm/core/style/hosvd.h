// The higher-order SVD of a third-order tensor (De Lathauwer, De Moor, Vandewalle 2000), the factorisation
// of eq. 4.1: P = Q ×1 S_1 ×2 S_2 ×3 S_3.
#pragma once

#include <array>

#include "core/result.h"
#include "core/style/style_types.h"

namespace keypose {

struct HosvdOptions {
  // Truncation rank per mode; 0 (or more than the mode's rank bound) keeps the full rank min(dims[n], the
  // product of the other dims). Truncating gives the truncated HOSVD (not the best low-rank approximation).
  std::array<int, 3> ranks{0, 0, 0};
};

// S_n: the leading ranks[n] left singular vectors of the mode-n unfolding (Eigen's BDCSVD); the core is
// P ×1 S_1ᵀ ×2 S_2ᵀ ×3 S_3ᵀ. At full rank the core is all-orthogonal (its mode-n slices are mutually
// orthogonal with norms the singular values of P_(n)) and P is reconstructed exactly. Each factor's column
// signs are fixed so that its largest-magnitude entry is positive (a deterministic result).
// kEmptyInput for an empty tensor, kInvalidArgument for a negative rank or a non-finite value.
Result<Hosvd> hosvd(const Tensor3& tensor, const HosvdOptions& options = {});

// Q ×1 S_1 ×2 S_2 ×3 S_3: the (truncated) reconstruction of the tensor.
Tensor3 reconstruct_tensor(const Hosvd& decomposition);

}  // namespace keypose
