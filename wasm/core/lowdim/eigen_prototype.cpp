#include "core/lowdim/eigen_prototype.h"

#include <algorithm>
#include <string>

#include <Eigen/SVD>

namespace keypose {
namespace {

// Right singular vectors and squared singular values of the mean-subtracted poses q (#poses by D).
void principal_directions(const Eigen::MatrixXd& q, Eigen::MatrixXd& directions, Eigen::VectorXd& lambda) {
  // BDCSVD: several times faster than JacobiSVD at the method's sizes (64 poses by 99) with the same
  // accuracy for the leading components.
  Eigen::BDCSVD<Eigen::MatrixXd> svd(q, Eigen::ComputeThinV);
  directions = svd.matrixV();
  lambda = svd.singularValues().array().square();
  for (Eigen::Index c = 0; c < directions.cols(); ++c) {
    Eigen::Index at = 0;
    directions.col(c).cwiseAbs().maxCoeff(&at);
    if (directions(at, c) < 0) directions.col(c) *= -1;
  }
}

std::vector<double> cumulative_share(const Eigen::VectorXd& lambda) {
  std::vector<double> rho(lambda.size());
  const double total = lambda.sum();
  double sum = 0;
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    sum += lambda[k];
    rho[k] = total > 0 ? std::min(sum / total, 1.0) : 0.0;
  }
  if (total > 0 && !rho.empty()) rho.back() = 1.0;  // exact despite rounding
  return rho;
}

}  // namespace

std::vector<int> EigenPrototype::columns(int dims) const {
  std::vector<int> out;
  if (approach == PrototypeApproach::kJoint) {
    for (int k = 0; k < dims; ++k) out.push_back(k);
  } else {
    const int per_axis = static_cast<int>(components.cols()) / 3;
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < dims; ++k) out.push_back(a * per_axis + k);
  }
  return out;
}

Result<EigenPrototype> build_eigen_prototype(const MatrixRX& poses, PrototypeApproach approach) {
  if (poses.rows() < 2)
    return make_error(ErrorCode::kNotEnoughData, "build_eigen_prototype: " + std::to_string(poses.rows()) +
                                                     " poses, at least 2 are needed");
  if (poses.cols() == 0 || poses.cols() % 3 != 0)
    return make_error(ErrorCode::kInvalidArgument, "build_eigen_prototype: pose width " +
                                                       std::to_string(poses.cols()) + " is not 3·#markers");
  if (!poses.allFinite())
    return make_error(ErrorCode::kInvalidArgument, "build_eigen_prototype: poses contain non-finite values");

  EigenPrototype out;
  out.approach = approach;
  out.mean = poses.colwise().mean().transpose();
  const Eigen::MatrixXd q = poses.rowwise() - out.mean.transpose();  // Q of eq. 3.6: K by 3N

  if (approach == PrototypeApproach::kJoint) {
    principal_directions(q, out.components, out.eigenvalues);
    return out;
  }
  // Approach 2: three PCAs of N-vectors, stored block-wise in 3N-space so that projection and rebuilding are
  // the same operations as in approach 1 (the axis blocks are mutually orthogonal).
  const Eigen::Index n = poses.cols() / 3;
  const Eigen::Index per_axis = std::min<Eigen::Index>(poses.rows(), n);
  out.components = Eigen::MatrixXd::Zero(poses.cols(), 3 * per_axis);
  out.eigenvalues = Eigen::VectorXd::Zero(3 * per_axis);
  for (int a = 0; a < 3; ++a) {
    Eigen::MatrixXd q_axis(q.rows(), n);
    for (Eigen::Index i = 0; i < n; ++i) q_axis.col(i) = q.col(3 * i + a);
    Eigen::MatrixXd directions;
    Eigen::VectorXd lambda;
    principal_directions(q_axis, directions, lambda);
    for (Eigen::Index k = 0; k < per_axis; ++k) {
      for (Eigen::Index i = 0; i < n; ++i) out.components(3 * i + a, a * per_axis + k) = directions(i, k);
      out.eigenvalues[a * per_axis + k] = lambda[k];
    }
  }
  return out;
}

std::vector<double> explained_variance(const EigenPrototype& prototype) {
  if (prototype.approach == PrototypeApproach::kJoint) return cumulative_share(prototype.eigenvalues);
  const int per_axis = static_cast<int>(prototype.eigenvalues.size()) / 3;
  Eigen::VectorXd combined = Eigen::VectorXd::Zero(per_axis);  // the K'-th of each axis together
  for (int a = 0; a < 3; ++a) combined += prototype.eigenvalues.segment(a * per_axis, per_axis);
  return cumulative_share(combined);
}

std::vector<std::vector<double>> explained_variance_by_axis(const EigenPrototype& prototype) {
  if (prototype.approach != PrototypeApproach::kPerAxis) return {};
  const int per_axis = static_cast<int>(prototype.eigenvalues.size()) / 3;
  std::vector<std::vector<double>> out;
  for (int a = 0; a < 3; ++a)
    out.push_back(cumulative_share(prototype.eigenvalues.segment(a * per_axis, per_axis)));
  return out;
}

}  // namespace keypose
