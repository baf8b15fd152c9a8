// Mode-n flattening of a third-order tensor and its inverse (dissertation Fig. 4.5).
#pragma once

#include <Eigen/Core>

#include "core/style/style_types.h"

namespace keypose {

// Mode-n unfolding A_(n): dims[n] rows, one column per fibre along mode n. Column order (Kolda & Bader):
// the remaining indices with the lower mode running fastest, so element (i0, i1, i2) of mode 1 goes to row
// i1, column i0 + I0·i2. De Lathauwer orders the columns cyclically instead; the left singular vectors (and
// so the HOSVD) do not depend on the column order. mode in 0..2 (asserted).
Eigen::MatrixXd unfold_tensor(const Tensor3& tensor, int mode);

// The inverse of unfold_tensor: matrix is dims[mode] by the product of the other dims (asserted).
Tensor3 fold_tensor(const Eigen::MatrixXd& matrix, int mode, const std::array<int, 3>& dims);

}  // namespace keypose
