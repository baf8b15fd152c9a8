#include "core/style/mode_product.h"

#include <cassert>

#include "core/style/unfold_tensor.h"

namespace keypose {

Tensor3 mode_product(const Tensor3& tensor, const Eigen::MatrixXd& matrix, int mode) {
  assert(mode >= 0 && mode < 3);
  assert(matrix.cols() == tensor.dims[mode]);
  std::array<int, 3> dims = tensor.dims;
  dims[mode] = static_cast<int>(matrix.rows());
  const Eigen::MatrixXd product = matrix * unfold_tensor(tensor, mode);
  return fold_tensor(product, mode, dims);
}

}  // namespace keypose
