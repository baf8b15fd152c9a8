#include "core/keypose/interpolation_error.h"

#include <cmath>

#include <gtest/gtest.h>

namespace keypose {
namespace {

MatrixRX one_marker_x(const std::vector<double>& x) {
  MatrixRX p = MatrixRX::Zero(static_cast<Eigen::Index>(x.size()), 3);
  for (size_t t = 0; t < x.size(); ++t) p(static_cast<Eigen::Index>(t), 0) = x[t];
  return p;
}

TEST(InterpolationError, KeyposesAtTheCornersRebuildExactly) {
  // One marker going out and back: the turn at frame 37 is the only corner.
  std::vector<double> x(100);
  for (int t = 0; t < 100; ++t) x[t] = 0.01 * std::abs(t - 37);
  auto e = interpolation_error(one_marker_x(x), {37});
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e->pose_count, 1);
  EXPECT_NEAR(e->keypose_mm, 0, 1e-9);
  EXPECT_GT(e->uniform_mm, 10);  // the evenly spaced pose (frame 50) cuts the corner
}

TEST(InterpolationError, KnownValueInMillimetres) {
  // x = 0, 1, 2/3, 1/3, 0 m: the keypose at frame 1 is exact; through the uniform pose at frame 2 frame 1 is
  // rebuilt at 1/3, 2/3 m off, which over 5 frames is a mean of 133.3 mm.
  auto e = interpolation_error(one_marker_x({0, 1, 2.0 / 3, 1.0 / 3, 0}), {1, 1, 99});
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e->pose_count, 1);  // the repeat and the frame outside the take are ignored
  EXPECT_NEAR(e->keypose_mm, 0, 1e-9);
  EXPECT_NEAR(e->uniform_mm, 2000.0 / 15, 1e-9);
}

TEST(InterpolationError, RejectsUnusableInput) {
  EXPECT_EQ(interpolation_error(one_marker_x({0}), {0}).error().code, ErrorCode::kEmptyInput);
  EXPECT_EQ(interpolation_error(one_marker_x({0, 1, 2}), {0, 2}).error().code, ErrorCode::kNotEnoughData);
  EXPECT_EQ(interpolation_error(MatrixRX(MatrixRX::Zero(4, 4)), {1}).error().code,
            ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
