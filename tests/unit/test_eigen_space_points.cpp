#include "core/lowdim/eigen_space_points.h"

#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "support/test_data.h"

namespace keypose {
namespace {

MatrixRX random_poses(int poses, int width, unsigned seed) {
  std::srand(seed);
  MatrixRX out = MatrixRX::Random(poses, width);
  return out;
}

TEST(EigenSpacePoints, Approach1GivesTheFirstThreeCoefficients) {
  const MatrixRX poses = random_poses(10, 12, 21);
  auto p = build_eigen_prototype(poses, PrototypeApproach::kJoint);
  ASSERT_TRUE(p.ok());
  auto points = eigen_space_points(*p, poses);
  ASSERT_TRUE(points.ok()) << points.error().message;
  ASSERT_EQ(points->rows(), 10);
  ASSERT_EQ(points->cols(), 3);
  for (int t = 0; t < 10; ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR((*points)(t, k), p->components.col(k).dot(poses.row(t).transpose() - p->mean), 1e-12);
  EXPECT_EQ(eigen_space_axis_names(PrototypeApproach::kJoint)[2], "c3");
}

TEST(EigenSpacePoints, Approach2GivesTheFirstComponentOfEachAxis) {
  const MatrixRX poses = random_poses(8, 15, 22);
  auto p = build_eigen_prototype(poses, PrototypeApproach::kPerAxis);
  ASSERT_TRUE(p.ok());
  auto points = eigen_space_points(*p, poses);
  ASSERT_TRUE(points.ok());
  const int per_axis = static_cast<int>(p->components.cols()) / 3;
  for (int t = 0; t < 8; ++t)
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_NEAR((*points)(t, axis),
                  p->components.col(axis * per_axis).dot(poses.row(t).transpose() - p->mean), 1e-12);
  // The x coordinate moves only with the poses' x values.
  MatrixRX shifted_y = poses;
  for (int i = 0; i < 5; ++i) shifted_y.col(3 * i + 1).array() += 0.5;
  auto moved = eigen_space_points(*p, shifted_y);
  ASSERT_TRUE(moved.ok());
  EXPECT_EIGEN_NEAR(moved->col(0), points->col(0), 1e-12);
  EXPECT_GT((moved->col(1) - points->col(1)).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ(eigen_space_axis_names(PrototypeApproach::kPerAxis)[0], "x1");
}

TEST(EigenSpacePoints, MissingCoordinatesAreZeroAndWrongWidthsAreRejected) {
  const MatrixRX two = random_poses(2, 6, 23);  // two poses: two components (one of them zero)
  auto p = build_eigen_prototype(two, PrototypeApproach::kJoint);
  ASSERT_TRUE(p.ok());
  ASSERT_LT(p->max_dims(), 3);
  auto points = eigen_space_points(*p, two);
  ASSERT_TRUE(points.ok());
  EXPECT_EQ(points->cols(), 3);
  EXPECT_EQ(points->col(2).cwiseAbs().maxCoeff(), 0.0);
  // The two poses lie on either side of their mean along the first component.
  EXPECT_NEAR((*points)(0, 0), -(*points)(1, 0), 1e-12);
  EXPECT_EQ(eigen_space_points(*p, MatrixRX::Zero(3, 9)).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
