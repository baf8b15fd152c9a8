#include "core/style/hosvd.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/SVD>

#include "core/style/mode_product.h"
#include "core/style/unfold_tensor.h"

namespace keypose {

Result<Hosvd> hosvd(const Tensor3& tensor, const HosvdOptions& options) {
  if (tensor.size() == 0) return make_error(ErrorCode::kEmptyInput, "hosvd: the tensor is empty");
  for (int n = 0; n < 3; ++n)
    if (options.ranks[n] < 0)
      return make_error(ErrorCode::kInvalidArgument, "hosvd: rank " + std::to_string(options.ranks[n]) +
                                                         " of mode " + std::to_string(n + 1) +
                                                         " is negative");
  for (double v : tensor.values)
    if (!std::isfinite(v))
      return make_error(ErrorCode::kInvalidArgument, "hosvd: the tensor has non-finite values");

  Hosvd out;
  for (int n = 0; n < 3; ++n) {
    const Eigen::MatrixXd unfolded = unfold_tensor(tensor, n);
    Eigen::BDCSVD<Eigen::MatrixXd> svd(unfolded, Eigen::ComputeThinU);
    const int bound = static_cast<int>(std::min(unfolded.rows(), unfolded.cols()));
    const int rank = options.ranks[n] == 0 ? bound : std::min(options.ranks[n], bound);
    out.ranks[n] = rank;
    out.singular_values[n] = svd.singularValues();
    Eigen::MatrixXd factor = svd.matrixU().leftCols(rank);
    for (int c = 0; c < rank; ++c) {
      Eigen::Index largest = 0;
      factor.col(c).cwiseAbs().maxCoeff(&largest);
      if (factor(largest, c) < 0) factor.col(c) *= -1;
    }
    out.factors[n] = std::move(factor);
  }
  Tensor3 core = tensor;
  for (int n = 0; n < 3; ++n) core = mode_product(core, out.factors[n].transpose(), n);
  out.core = std::move(core);
  return out;
}

Tensor3 reconstruct_tensor(const Hosvd& h) {
  Tensor3 t = h.core;
  for (int n = 0; n < 3; ++n) t = mode_product(t, h.factors[n], n);
  return t;
}

}  // namespace keypose
