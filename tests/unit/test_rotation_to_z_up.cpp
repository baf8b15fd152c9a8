#include "core/io/rotation_to_z_up.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace keypose {
namespace {

TEST(RotationToZUp, EveryUpAxisIsTurnedToPlusZByAProperRotation) {
  const std::pair<char, Eigen::Vector3d> axes[] = {
      {'x', Eigen::Vector3d::UnitX()}, {'y', Eigen::Vector3d::UnitY()}, {'z', Eigen::Vector3d::UnitZ()}};
  for (const auto& [axis, unit] : axes)
    for (bool negative : {false, true}) {
      const Eigen::Matrix3d r = rotation_to_z_up(axis, negative);
      EXPECT_NEAR(r.determinant(), 1.0, 1e-12) << axis << negative;
      EXPECT_TRUE((r * r.transpose()).isIdentity(1e-12)) << axis << negative;
      const Eigen::Vector3d up = negative ? Eigen::Vector3d(-unit) : unit;
      EXPECT_TRUE((r * up).isApprox(Eigen::Vector3d::UnitZ())) << axis << negative;
    }
}

TEST(RotationToZUp, YUpIsPlus90DegreesAboutXAndKeepsX) {
  // (x, y, z) → (x, −z, y), the rotation the TRC, BVH, ASF and skeleton-JSON headers state.
  EXPECT_TRUE((rotation_to_z_up('y') * Eigen::Vector3d(1, 2, 3)).isApprox(Eigen::Vector3d(1, -3, 2)));
  EXPECT_TRUE((rotation_to_z_up('Y') * Eigen::Vector3d(1, 2, 3)).isApprox(Eigen::Vector3d(1, -3, 2)));
  EXPECT_TRUE((rotation_to_z_up('x') * Eigen::Vector3d(1, 2, 3)).isApprox(Eigen::Vector3d(-3, 2, 1)));
  EXPECT_TRUE((rotation_to_z_up('z', true) * Eigen::Vector3d(1, 2, 3)).isApprox(Eigen::Vector3d(1, -2, -3)));
  EXPECT_TRUE(rotation_to_z_up('z').isIdentity());
  EXPECT_TRUE(rotation_to_z_up('?').isIdentity());
}

}  // namespace
}  // namespace keypose
