#include "core/lowdim/reconstruct_motion.h"

#include <cstdlib>

#include <gtest/gtest.h>

#include "support/test_data.h"

namespace keypose {
namespace {

MatrixRX low_rank_poses(int poses, int width, int rank, unsigned seed) {
  std::srand(seed);
  const Eigen::MatrixXd basis = Eigen::MatrixXd::Random(width, rank);
  const Eigen::MatrixXd coefficients = Eigen::MatrixXd::Random(poses, rank);
  const Eigen::RowVectorXd mean = Eigen::RowVectorXd::Random(width);
  MatrixRX out = (coefficients * basis.transpose()).rowwise() + mean;
  return out;
}

TEST(ReconstructMotion, ALowRankSetIsRebuiltExactlyWithItsRankAndNotWithLess) {
  const MatrixRX poses = low_rank_poses(50, 99, 4, 11);
  auto p = build_eigen_prototype(poses.topRows(20));  // prototype from a subset, applied to all
  ASSERT_TRUE(p.ok());
  auto exact = reconstruct_motion(*p, poses, 4);
  ASSERT_TRUE(exact.ok()) << exact.error().message;
  EXPECT_EQ(exact->coefficients.rows(), 50);
  EXPECT_EQ(exact->coefficients.cols(), 4);
  EXPECT_EIGEN_NEAR(exact->rebuilt, poses, 1e-9);
  auto short_of_rank = reconstruct_motion(*p, poses, 3);
  ASSERT_TRUE(short_of_rank.ok());
  EXPECT_GT((short_of_rank->rebuilt - poses).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(ReconstructMotion, CoefficientsAreTheProjectionOnTheComponents) {
  const MatrixRX poses = low_rank_poses(12, 9, 3, 12);
  auto p = build_eigen_prototype(poses);
  ASSERT_TRUE(p.ok());
  auto low = reconstruct_motion(*p, poses, 2);
  ASSERT_TRUE(low.ok());
  for (int t = 0; t < 12; ++t)
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(low->coefficients(t, k), p->components.col(k).dot(poses.row(t).transpose() - p->mean),
                  1e-12);
  // The first coefficient of the training poses has variance λ_1 (sum of squares).
  EXPECT_NEAR(low->coefficients.col(0).squaredNorm(), p->eigenvalues[0], 1e-9);
  auto again = rebuild_from_coefficients(*p, low->coefficients, 2);
  ASSERT_TRUE(again.ok());
  EXPECT_EIGEN_NEAR(*again, low->rebuilt, 1e-12);
}

TEST(ReconstructMotion, Approach2RecombinesTheThreeAxes) {
  // x of each marker follows one pattern, y another, z a third: rank 1 per axis, rank 3 jointly.
  MatrixRX poses(30, 3 * 5);
  for (int t = 0; t < 30; ++t)
    for (int i = 0; i < 5; ++i) {
      poses(t, 3 * i + 0) = std::sin(0.3 * t) * (i + 1) + 0.1 * i;
      poses(t, 3 * i + 1) = std::cos(0.5 * t) * (2 - i) - 0.2;
      poses(t, 3 * i + 2) = (t % 7) * 0.1 * (i % 3) + 1.0;
    }
  auto per_axis = build_eigen_prototype(poses, PrototypeApproach::kPerAxis);
  ASSERT_TRUE(per_axis.ok());
  auto one = reconstruct_motion(*per_axis, poses, 1);
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->coefficients.cols(), 3);  // one x, one y, one z coefficient
  EXPECT_EIGEN_NEAR(one->rebuilt, poses, 1e-9);
  // Approach 1 with one component cannot do this.
  auto joint = build_eigen_prototype(poses, PrototypeApproach::kJoint);
  ASSERT_TRUE(joint.ok());
  auto joint_one = reconstruct_motion(*joint, poses, 1);
  ASSERT_TRUE(joint_one.ok());
  EXPECT_GT((joint_one->rebuilt - poses).cwiseAbs().maxCoeff(), 0.05);
}

TEST(ReconstructMotion, AddingDimensionsOneByOneEqualsRebuildingAtOnce) {
  const MatrixRX poses = low_rank_poses(25, 18, 6, 13);
  for (auto approach : {PrototypeApproach::kJoint, PrototypeApproach::kPerAxis}) {
    auto p = build_eigen_prototype(poses, approach);
    ASSERT_TRUE(p.ok());
    auto coefficients = project_motion(*p, poses, 4);
    ASSERT_TRUE(coefficients.ok());
    MatrixRX rebuilt = MatrixRX::Zero(25, 18).rowwise() + p->mean.transpose();
    for (int dim = 1; dim <= 4; ++dim) {
      add_dimension(*p, *coefficients, 4, dim, rebuilt);
      auto direct = reconstruct_motion(*p, poses, dim);
      ASSERT_TRUE(direct.ok());
      EXPECT_EIGEN_NEAR(rebuilt, direct->rebuilt, 1e-10);
    }
  }
}

TEST(ReconstructMotion, RejectsDimsOutOfRangeAndWrongWidths) {
  auto p = build_eigen_prototype(low_rank_poses(5, 9, 2, 14));
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(reconstruct_motion(*p, MatrixRX::Zero(3, 9), 0).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(reconstruct_motion(*p, MatrixRX::Zero(3, 9), 6).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(reconstruct_motion(*p, MatrixRX::Zero(3, 12), 2).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(rebuild_from_coefficients(*p, MatrixRX::Zero(3, 3), 2).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
