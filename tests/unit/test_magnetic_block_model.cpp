#include "core/body/magnetic_block_model.h"

#include <cmath>
#include <set>
#include <utility>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "support/test_data.h"

namespace keypose {
namespace {

int marker(const char* name) {
  return body_model().index_of(name);
}

MatrixRX rest_pose_positions() {
  MatrixRX p(1, 3 * kBodyMarkerCount);
  for (int b = 0; b < kBodyMarkerCount; ++b)
    p.block<1, 3>(0, 3 * b) = body_model().markers[b].rest.transpose();
  return p;
}

SensorPoses one_frame_at_rest() {
  SensorPoses poses;
  poses.positions = MatrixRX::Zero(1, 3 * kMagneticSensorCount);
  poses.euler_deg = MatrixRX::Zero(1, 3 * kMagneticSensorCount);
  poses.valid = ValidityRX::Ones(1, kMagneticSensorCount);
  return poses;
}

TEST(MagneticBlockModel, EachElementaryRotationTurnsTheWayItsMatrixSays) {
  // Rx(90°) takes +y to +z, Ry(90°) takes +z to +x, Rz(90°) takes +x to +y (eqs. B.3–B.5).
  EXPECT_EIGEN_NEAR(rotation_from_euler_deg(90, 0, 0) * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                    1e-12);
  EXPECT_EIGEN_NEAR(rotation_from_euler_deg(0, 90, 0) * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                    1e-12);
  EXPECT_EIGEN_NEAR(rotation_from_euler_deg(0, 0, 90) * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                    1e-12);
}

TEST(MagneticBlockModel, RotationsComposeAsRzRyRxSoXTurnsFirst) {
  // Rz·Rx: +y → (Rx) +z → (Rz leaves z) +z. The other order would give -x.
  EXPECT_EIGEN_NEAR(rotation_from_euler_deg(90, 0, 90) * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                    1e-12);
  // Rz(30)·Ry(20)·Rx(10) against Eigen's own composition.
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_EIGEN_NEAR(rotation_from_euler_deg(10, 20, 30), expected, 1e-12);
}

TEST(MagneticBlockModel, EulerAnglesComeBackFromTheirRotation) {
  for (const Eigen::Vector3d angles : {Eigen::Vector3d(10, 20, 30), Eigen::Vector3d(-170, 80, 45),
                                       Eigen::Vector3d(120, -60, -150), Eigen::Vector3d(0, 0, 0)})
    EXPECT_EIGEN_NEAR(euler_deg_from_rotation(rotation_from_euler_deg(angles[0], angles[1], angles[2])),
                      angles, 1e-9);
  // At β = 90° only the rotation is defined, not the split between α and γ.
  const Eigen::Matrix3d locked = rotation_from_euler_deg(25, 90, 40);
  const Eigen::Vector3d e = euler_deg_from_rotation(locked);
  EXPECT_NEAR(e[1], 90, 1e-6);
  EXPECT_EIGEN_NEAR(rotation_from_euler_deg(e[0], e[1], e[2]), locked, 1e-9);
}

TEST(MagneticBlockModel, TheTableModelHoldsTablesC4AndC5) {
  const MagneticBlockModel& m = table_block_model();
  EXPECT_EQ(m.sensor[marker("LFWT")], magnetic_sensor_index("waist"));
  EXPECT_EIGEN_NEAR(m.offset_in[marker("LFWT")], Eigen::Vector3d(-2.6, -5.5, 7.2), 1e-12);
  EXPECT_EQ(m.sensor[marker("LTHI")], magnetic_sensor_index("left_knee"));
  EXPECT_EIGEN_NEAR(m.offset_in[marker("LTHI")], Eigen::Vector3d(-3.5, -2.4, 2.3), 1e-12);
  EXPECT_EIGEN_NEAR(m.offset_in[marker("RTOE")], Eigen::Vector3d(-2.0, -7.0, 2.0), 1e-12);
  EXPECT_EIGEN_NEAR(m.offset_in[marker("T10")], Eigen::Vector3d(2.4, 0.0, 10.5), 1e-12);
  // The four markers the tables leave out sit on their sensors.
  for (const char* n : {"RKNE", "LKNE", "RHEE", "LHEE"}) EXPECT_EQ(m.offset_in[marker(n)].norm(), 0) << n;
  // Every sensor carries a marker; the reference height is the rest pose's head height.
  std::set<int> used(m.sensor.begin(), m.sensor.end());
  EXPECT_EQ(used.size(), static_cast<size_t>(kMagneticSensorCount));
  EXPECT_NEAR(m.reference_height_m, (1.66 + 1.66 + 1.63 + 1.63) / 4, 1e-9);
}

TEST(MagneticBlockModel, AKnownRotationMovesAKnownOffsetWhereExpected) {
  const MagneticBlockModel& m = table_block_model();
  SensorPoses poses = one_frame_at_rest();
  const int waist = magnetic_sensor_index("waist");
  poses.positions.block<1, 3>(0, 3 * waist) << 1.0, 2.0, 0.9;
  poses.euler_deg.block<1, 3>(0, 3 * waist) << 0, 0, 90;  // γ = 90°: local x → global y, local y → global -x
  const MagneticMarkers out = convert_sensors_to_markers(poses, m, m.reference_height_m);
  // LFWT (-2.6, -5.5, 7.2) in → (5.5, -2.6, 7.2) in, from the sensor.
  const Eigen::Vector3d lfwt = out.positions.block<1, 3>(0, 3 * marker("LFWT")).transpose();
  EXPECT_EIGEN_NEAR(lfwt, Eigen::Vector3d(1.0 + 5.5 * 0.0254, 2.0 - 2.6 * 0.0254, 0.9 + 7.2 * 0.0254), 1e-12);
  // A performer twice the reference height: offsets twice as long.
  const MagneticMarkers tall = convert_sensors_to_markers(poses, m, 2 * m.reference_height_m);
  EXPECT_EIGEN_NEAR((tall.positions.block<1, 3>(0, 3 * marker("LFWT")).transpose()),
                    Eigen::Vector3d(1.0 + 11.0 * 0.0254, 2.0 - 5.2 * 0.0254, 0.9 + 14.4 * 0.0254), 1e-12);
}

TEST(MagneticBlockModel, AMissingSensorLeavesOnlyItsMarkersInvalid) {
  SensorPoses poses = one_frame_at_rest();
  poses.valid(0, magnetic_sensor_index("head")) = 0;
  const MagneticMarkers out = convert_sensors_to_markers(poses, table_block_model(), 1.6);
  for (int b = 0; b < kBodyMarkerCount; ++b) {
    const bool on_head = table_block_model().sensor[b] == magnetic_sensor_index("head");
    EXPECT_EQ(out.valid(0, b), on_head ? 0 : 1) << body_model().markers[b].name;
  }
  EXPECT_EQ(out.valid.cast<int>().sum(), kBodyMarkerCount - 4);
}

TEST(MagneticBlockModel, DerivedTrunkFramesAreUpRightForwardInTheRestPose) {
  // Rest pose: +x is the performer's right, +y the front, +z up. Trunk blocks: local x up, y right, z
  // forward.
  const SensorPoses poses = derive_sensor_poses(rest_pose_positions());
  Eigen::Matrix3d expected;
  expected << 0, 1, 0,  //
      0, 0, 1,          //
      1, 0, 0;
  auto rotation_of = [&](const char* block) {
    const int s = magnetic_sensor_index(block);
    EXPECT_EQ(poses.valid(0, s), 1) << block;
    const Eigen::Vector3d e = poses.euler_deg.block<1, 3>(0, 3 * s).transpose();
    return rotation_from_euler_deg(e[0], e[1], e[2]);
  };
  EXPECT_EIGEN_NEAR(rotation_of("chest"), expected, 1e-9);
  // The waist and head frames tilt with their markers: the rest pose's back waist markers sit 2 cm above the
  // front ones (21 cm apart), its front head markers 3 cm above the back ones (16 cm apart).
  for (const char* block : {"waist", "head"})
    EXPECT_EIGEN_NEAR(rotation_of(block).col(1), Eigen::Vector3d::UnitX(), 1e-9);
  EXPECT_EIGEN_NEAR(rotation_of("waist").col(2),
                    Eigen::Vector3d(Eigen::Vector3d(0, 0.21, -0.02).normalized()), 1e-9);
  EXPECT_EIGEN_NEAR(rotation_of("head").col(2), Eigen::Vector3d(Eigen::Vector3d(0, 0.16, 0.03).normalized()),
                    1e-9);
  // The waist sensor sits between the back waist markers.
  EXPECT_EIGEN_NEAR(
      (poses.positions.block<1, 3>(0, 3 * magnetic_sensor_index("waist")).transpose()),
      ((body_model().markers[marker("LBWT")].rest + body_model().markers[marker("RBWT")].rest) / 2), 1e-12);
}

TEST(MagneticBlockModel, OffsetsMeasuredOnAPosePlaceEveryMarkerBackOnIt) {
  const MatrixRX rest = rest_pose_positions();
  const SensorPoses poses = derive_sensor_poses(rest);
  ASSERT_EQ(poses.valid.cast<int>().sum(), kMagneticSensorCount);
  const double height = head_height(rest, 0);
  EXPECT_NEAR(height, table_block_model().reference_height_m, 1e-12);
  const MagneticBlockModel measured = measure_block_model(rest, poses, height);
  const MagneticMarkers back = convert_sensors_to_markers(poses, measured, height);
  EXPECT_EIGEN_NEAR(back.positions, rest, 1e-12);
  // Converted for a performer 10 % taller, every marker is 10 % further from its sensor.
  const MagneticMarkers taller = convert_sensors_to_markers(poses, measured, 1.1 * height);
  const int lfhd = marker("LFHD"), head = magnetic_sensor_index("head");
  const Eigen::Vector3d sensor = poses.positions.block<1, 3>(0, 3 * head).transpose();
  EXPECT_NEAR((taller.positions.block<1, 3>(0, 3 * lfhd).transpose() - sensor).norm(),
              1.1 * (rest.block<1, 3>(0, 3 * lfhd).transpose() - sensor).norm(), 1e-12);
}

TEST(MagneticBlockModel, CoincidentMarkersGiveNoFrameRatherThanNaN) {
  const SensorPoses poses = derive_sensor_poses(MatrixRX::Zero(2, 3 * kBodyMarkerCount));
  EXPECT_EQ(poses.valid.cast<int>().sum(), 0);
  EXPECT_FALSE(poses.euler_deg.array().isNaN().any());
}

}  // namespace
}  // namespace keypose
