#include "core/lowdim/eigen_prototype.h"

#include <algorithm>
#include <cstdlib>
#include <limits>

#include <gtest/gtest.h>

#include "support/test_data.h"

namespace keypose {
namespace {

// poses = mean + coefficients · basisᵀ with a known rank.
MatrixRX low_rank_poses(int poses, int width, int rank, unsigned seed) {
  std::srand(seed);
  const Eigen::MatrixXd basis = Eigen::MatrixXd::Random(width, rank);
  const Eigen::MatrixXd coefficients = Eigen::MatrixXd::Random(poses, rank);
  const Eigen::RowVectorXd mean = Eigen::RowVectorXd::Random(width);
  MatrixRX out = (coefficients * basis.transpose()).rowwise() + mean;
  return out;
}

TEST(EigenPrototype, MeanAndOrthonormalComponentsOfALowRankSet) {
  const MatrixRX poses = low_rank_poses(40, 99, 5, 1);
  auto p = build_eigen_prototype(poses);
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EIGEN_NEAR(p->mean, Eigen::VectorXd(poses.colwise().mean().transpose()), 1e-12);
  EXPECT_EQ(p->components.rows(), 99);
  EXPECT_EQ(p->max_dims(), 40);
  const Eigen::MatrixXd gram = p->components.leftCols(5).transpose() * p->components.leftCols(5);
  EXPECT_EIGEN_NEAR(gram, Eigen::MatrixXd::Identity(5, 5), 1e-10);
  // Eigenvalues decrease and vanish beyond the rank.
  for (int k = 1; k < 40; ++k) EXPECT_LE(p->eigenvalues[k], p->eigenvalues[k - 1] + 1e-12);
  EXPECT_GT(p->eigenvalues[4], 1e-3);
  EXPECT_LT(p->eigenvalues[5], 1e-20 * p->eigenvalues[0] + 1e-20);
  // λ are squared singular values: their sum is the total squared deviation from the mean.
  const MatrixRX centred = poses.rowwise() - p->mean.transpose();
  EXPECT_NEAR(p->eigenvalues.sum(), centred.squaredNorm(), 1e-9 * centred.squaredNorm());
}

TEST(EigenPrototype, RhoIsMonotoneAndReachesOneAtTheRank) {
  auto p = build_eigen_prototype(low_rank_poses(30, 99, 4, 2));
  ASSERT_TRUE(p.ok());
  const std::vector<double> rho = explained_variance(*p);
  ASSERT_EQ(rho.size(), 30u);
  for (size_t k = 1; k < rho.size(); ++k) EXPECT_GE(rho[k], rho[k - 1]);
  EXPECT_GT(rho[0], 0.2);
  EXPECT_LT(rho[2], 1 - 1e-6);
  EXPECT_NEAR(rho[3], 1.0, 1e-12);
  EXPECT_EQ(rho.back(), 1.0);
}

TEST(EigenPrototype, RhoMatchesEquation310ForKnownSingularValues) {
  // Four poses along two orthogonal directions with spreads 3 and 1: λ = 2·3², 2·1² after the mean.
  MatrixRX poses = MatrixRX::Zero(4, 6);
  poses(0, 0) = 3;
  poses(1, 0) = -3;
  poses(2, 4) = 1;
  poses(3, 4) = -1;
  auto p = build_eigen_prototype(poses);
  ASSERT_TRUE(p.ok());
  EXPECT_NEAR(p->eigenvalues[0], 18, 1e-12);
  EXPECT_NEAR(p->eigenvalues[1], 2, 1e-12);
  EXPECT_NEAR(explained_variance(*p)[0], 0.9, 1e-12);
  EXPECT_NEAR(std::abs(p->components(0, 0)), 1, 1e-12);
  EXPECT_GT(p->components(0, 0), 0);  // sign fixed: the largest entry is positive
}

TEST(EigenPrototype, Approach2IsThreeSeparatePcasOfXYAndZ) {
  const MatrixRX poses = low_rank_poses(20, 18, 9, 3);  // 6 markers
  auto p = build_eigen_prototype(poses, PrototypeApproach::kPerAxis);
  ASSERT_TRUE(p.ok());
  ASSERT_EQ(p->max_dims(), 6);  // min(20 poses, 6 markers) per axis
  ASSERT_EQ(p->components.cols(), 18);
  for (int a = 0; a < 3; ++a) {
    MatrixRX axis(20, 6);
    for (int i = 0; i < 6; ++i) axis.col(i) = poses.col(3 * i + a);
    auto separate = build_eigen_prototype(axis);  // one PCA of the axis's N-vectors alone
    ASSERT_TRUE(separate.ok());
    EXPECT_EIGEN_NEAR(Eigen::VectorXd(p->eigenvalues.segment(6 * a, 6)), separate->eigenvalues, 1e-9);
    for (int k = 0; k < 6; ++k)
      for (int i = 0; i < 6; ++i) {
        for (int b = 0; b < 3; ++b) {
          const double entry = p->components(3 * i + b, 6 * a + k);
          if (b == a) {
            if (separate->eigenvalues[k] > 1e-9) EXPECT_NEAR(entry, separate->components(i, k), 1e-9);
          } else {
            EXPECT_EQ(entry, 0.0) << "axis " << a << " component " << k << " leaks into axis " << b;
          }
        }
      }
  }
  const auto by_axis = explained_variance_by_axis(*p);
  ASSERT_EQ(by_axis.size(), 3u);
  const std::vector<double> rho = explained_variance(*p);
  // Combined ρ at K' lies between the axes' ρ at K'.
  for (int k = 0; k < 6; ++k) {
    EXPECT_GE(rho[k], std::min({by_axis[0][k], by_axis[1][k], by_axis[2][k]}) - 1e-12);
    EXPECT_LE(rho[k], std::max({by_axis[0][k], by_axis[1][k], by_axis[2][k]}) + 1e-12);
  }
  EXPECT_EQ(p->columns(2), (std::vector<int>{0, 1, 6, 7, 12, 13}));
}

TEST(EigenPrototype, RejectsTooFewPosesAndBadWidths) {
  EXPECT_EQ(build_eigen_prototype(MatrixRX::Zero(1, 99)).error().code, ErrorCode::kNotEnoughData);
  EXPECT_EQ(build_eigen_prototype(MatrixRX::Zero(5, 98)).error().code, ErrorCode::kInvalidArgument);
  MatrixRX bad = MatrixRX::Zero(3, 6);
  bad(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(build_eigen_prototype(bad).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
