// The mode-n product of a third-order tensor with a matrix (De Lathauwer et al. 2000): (A ×n U)_(n) = U
// A_(n).
#pragma once

#include <Eigen/Core>

#include "core/style/style_types.h"

namespace keypose {

// tensor: I0 by I1 by I2; matrix: J by dims[mode]. Result: the tensor with dims[mode] replaced by J.
// Asserts the mode and the matrix's width (a programmer error).
Tensor3 mode_product(const Tensor3& tensor, const Eigen::MatrixXd& matrix, int mode);

}  // namespace keypose
