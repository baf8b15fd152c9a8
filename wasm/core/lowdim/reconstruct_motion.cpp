#include "core/lowdim/reconstruct_motion.h"

#include <cassert>
#include <string>

namespace keypose {
namespace {

Result<Eigen::MatrixXd> selected_components(const EigenPrototype& prototype, int dims) {
  if (dims < 1 || dims > prototype.max_dims())
    return make_error(ErrorCode::kInvalidArgument, "reconstruct_motion: dims " + std::to_string(dims) +
                                                       " is outside 1.." +
                                                       std::to_string(prototype.max_dims()));
  const std::vector<int> columns = prototype.columns(dims);
  Eigen::MatrixXd out(prototype.components.rows(), static_cast<Eigen::Index>(columns.size()));
  for (size_t c = 0; c < columns.size(); ++c)
    out.col(static_cast<Eigen::Index>(c)) = prototype.components.col(columns[c]);
  return out;
}

}  // namespace

Result<MatrixRX> project_motion(const EigenPrototype& prototype, const MatrixRX& poses, int dims) {
  if (poses.cols() != prototype.mean.size())
    return make_error(ErrorCode::kInvalidArgument,
                      "reconstruct_motion: poses have " + std::to_string(poses.cols()) +
                          " columns, the prototype " + std::to_string(prototype.mean.size()));
  auto basis = selected_components(prototype, dims);
  if (!basis) return basis.error();
  const MatrixRX centred = poses.rowwise() - prototype.mean.transpose();
  MatrixRX coefficients = centred * *basis;
  return coefficients;
}

Result<LowDimMotion> reconstruct_motion(const EigenPrototype& prototype, const MatrixRX& poses, int dims) {
  auto coefficients = project_motion(prototype, poses, dims);
  if (!coefficients) return coefficients.error();
  auto rebuilt = rebuild_from_coefficients(prototype, *coefficients, dims);
  if (!rebuilt) return rebuilt.error();
  return LowDimMotion{std::move(coefficients).value(), std::move(rebuilt).value()};
}

Result<MatrixRX> rebuild_from_coefficients(const EigenPrototype& prototype, const MatrixRX& coefficients,
                                           int dims) {
  auto basis = selected_components(prototype, dims);
  if (!basis) return basis.error();
  if (coefficients.cols() != basis->cols())
    return make_error(ErrorCode::kInvalidArgument,
                      "rebuild_from_coefficients: " + std::to_string(coefficients.cols()) +
                          " coefficients per frame, " + std::to_string(basis->cols()) +
                          " expected for dims " + std::to_string(dims));
  MatrixRX out = (coefficients * basis->transpose()).rowwise() + prototype.mean.transpose();
  return out;
}

void add_dimension(const EigenPrototype& prototype, const MatrixRX& coefficients, int max_dims, int dim,
                   MatrixRX& rebuilt) {
  assert(dim >= 1 && dim <= max_dims && max_dims <= prototype.max_dims());
  const int axes = prototype.approach == PrototypeApproach::kJoint ? 1 : 3;
  const int per_axis = static_cast<int>(prototype.components.cols()) / axes;
  assert(coefficients.cols() == axes * max_dims && coefficients.rows() == rebuilt.rows());
  for (int a = 0; a < axes; ++a)
    rebuilt.noalias() += coefficients.col(a * max_dims + dim - 1) *
                         prototype.components.col(a * per_axis + dim - 1).transpose();
}

}  // namespace keypose
