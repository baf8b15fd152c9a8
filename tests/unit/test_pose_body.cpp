#include "core/synth/pose_body.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/body/body_model.h"
#include "core/synth/synth_options.h"

namespace keypose {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Eigen::Vector3d marker(const Eigen::RowVectorXd& row, const char* name) {
  const int i = body_model().index_of(name);
  return Eigen::Vector3d(row[3 * i], row[3 * i + 1], row[3 * i + 2]);
}

Eigen::Vector3d waist_centre(const Eigen::RowVectorXd& row) {
  return (marker(row, "LFWT") + marker(row, "RFWT") + marker(row, "LBWT") + marker(row, "RBWT")) / 4;
}

// Distance of every marker to its parent (the waist centre for level-1 markers).
std::array<double, kBodyMarkerCount> link_lengths(const Eigen::RowVectorXd& row) {
  const BodyModel& model = body_model();
  std::array<double, kBodyMarkerCount> out{};
  const Eigen::Vector3d centre = waist_centre(row);
  for (int i = 0; i < kBodyMarkerCount; ++i) {
    const int parent = model.markers[i].parent;
    const Eigen::Vector3d p(row[3 * i], row[3 * i + 1], row[3 * i + 2]);
    const Eigen::Vector3d q =
        parent == kBodyCenter ? centre
                              : Eigen::Vector3d(row[3 * parent], row[3 * parent + 1], row[3 * parent + 2]);
    out[i] = (p - q).norm();
  }
  return out;
}

TEST(PoseBody, ZeroAnglesGiveTheBodyModelsRestPoseAtThePlacement) {
  const BodyModel& model = body_model();
  const BodyShape shape = body_shape({});
  const Eigen::RowVectorXd row = pose_body(shape, JointAngles{}, {0.5, -1.0, 0.0});
  const Eigen::Vector3d centre = model.rest_center();
  for (int i = 0; i < kBodyMarkerCount; ++i) {
    const Eigen::Vector3d expected =
        model.markers[i].rest - Eigen::Vector3d(centre.x() - 0.5, centre.y() + 1.0, 0);
    EXPECT_NEAR(row[3 * i], expected.x(), 1e-12) << model.markers[i].name;
    EXPECT_NEAR(row[3 * i + 1], expected.y(), 1e-12) << model.markers[i].name;
    EXPECT_NEAR(row[3 * i + 2], expected.z(), 1e-12) << model.markers[i].name;
  }
}

TEST(PoseBody, EveryLinkKeepsThePerformersLengthInAnyPose) {
  BodyProportions body;
  body.height_scale = 1.08;
  body.arm_ratio = 0.95;
  body.leg_ratio = 1.04;
  body.shoulder_ratio = 1.07;
  const BodyShape shape = body_shape(body);
  SynthRandom rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    JointAngles a{};
    for (double& v : a) v = rng.uniform(-1.5, 1.5);
    const BodyPlacement place{rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-4, 4)};
    const auto lengths = link_lengths(pose_body(shape, a, place));
    for (int i = 0; i < kBodyMarkerCount; ++i)
      ASSERT_NEAR(lengths[i], shape.limb_lengths[i], 1e-12)
          << body_model().markers[i].name << " trial " << trial;
  }
}

TEST(PoseBody, ProportionsScaleTheirLinks) {
  const BodyModel& model = body_model();
  BodyProportions body;
  body.height_scale = 1.1;
  body.arm_ratio = 1.05;
  const BodyShape shape = body_shape(body);
  const int elbow = model.index_of("RELB"), knee = model.index_of("RKNE"), toe = model.index_of("RTOE");
  EXPECT_NEAR(shape.limb_lengths[elbow], model.markers[elbow].limb_length * 1.1 * 1.05, 1e-12);
  EXPECT_NEAR(shape.limb_lengths[knee], model.markers[knee].limb_length * 1.1, 1e-12);
  EXPECT_NEAR(shape.limb_lengths[toe], model.markers[toe].limb_length * 1.1, 1e-12);
  // A taller performer stands taller: the head is 10 % higher above the floor.
  const double head = marker(pose_body(shape, JointAngles{}, {}), "LFHD").z();
  EXPECT_NEAR(head, model.markers[model.index_of("LFHD")].rest.z() * 1.1, 1e-9);
}

TEST(PoseBody, ArmAnglesMoveTheArmWhereTheirNamesSay) {
  const BodyShape shape = body_shape({});
  JointAngles a{};
  a[kRShoulderElevation] = 90 * kDeg;  // plane 0: straight out to the right side
  Eigen::RowVectorXd row = pose_body(shape, a, {});
  Eigen::Vector3d upper = marker(row, "RELB") - marker(row, "RSHO");
  EXPECT_GT(upper.x(), 0.95 * upper.norm());
  a[kRShoulderPlane] = 90 * kDeg;  // forwards
  row = pose_body(shape, a, {});
  upper = marker(row, "RELB") - marker(row, "RSHO");
  EXPECT_GT(upper.y(), 0.95 * upper.norm());
  // Elbow bent 90° with the arm hanging: the forearm points forwards.
  JointAngles e{};
  e[kRElbowFlex] = 90 * kDeg;
  row = pose_body(shape, e, {});
  const Eigen::Vector3d fore = marker(row, "RWRA") - marker(row, "RELB");
  EXPECT_GT(fore.y(), 0.9 * fore.norm());
}

TEST(PoseBody, TheSameAnglesOnBothSidesGiveAMirrorImage) {
  const BodyShape shape = body_shape({});
  JointAngles a{};
  a[kRShoulderElevation] = a[kLShoulderElevation] = 70 * kDeg;
  a[kRShoulderPlane] = a[kLShoulderPlane] = 30 * kDeg;
  a[kRShoulderTwist] = a[kLShoulderTwist] = 40 * kDeg;
  a[kRElbowFlex] = a[kLElbowFlex] = 60 * kDeg;
  a[kRHipFlex] = a[kLHipFlex] = 20 * kDeg;
  a[kRHipAbduction] = a[kLHipAbduction] = 10 * kDeg;
  const Eigen::RowVectorXd row = pose_body(shape, a, {});
  const Eigen::Vector3d centre = waist_centre(row);
  for (auto [r, l] : {std::pair{"RELB", "LELB"},
                      {"RWRA", "LWRA"},
                      {"RFIN", "LFIN"},
                      {"RKNE", "LKNE"},
                      {"RANK", "LANK"},
                      {"RTOE", "LTOE"}}) {
    const Eigen::Vector3d pr = marker(row, r) - centre, pl = marker(row, l) - centre;
    EXPECT_NEAR(pr.x(), -pl.x(), 1e-9) << r;
    EXPECT_NEAR(pr.y(), pl.y(), 1e-9) << r;
    EXPECT_NEAR(pr.z(), pl.z(), 1e-9) << r;
  }
  EXPECT_GT(marker(row, "RWRA").x(), marker(row, "RSHO").x());  // the right hand is out on the right
}

TEST(PoseBody, TrunkFlexBendsForwardsAndHeadingTurnsTheFront) {
  const BodyShape shape = body_shape({});
  JointAngles a{};
  a[kTrunkFlex] = 30 * kDeg;
  Eigen::RowVectorXd row = pose_body(shape, a, {});
  const Eigen::Vector3d neck = marker(row, "C7") - waist_centre(row);
  EXPECT_NEAR(std::atan2(neck.y(), neck.z()) - std::atan2(-0.08 - (-0.005), 1.47 - 1.01), 30 * kDeg, 1e-9);
  // Heading +90°: the front (sternum minus the back) points to -X.
  row = pose_body(shape, JointAngles{}, {0, 0, 90 * kDeg});
  const Eigen::Vector3d front = marker(row, "STRN") - marker(row, "T10");
  EXPECT_LT(front.x(), -0.2);
  EXPECT_NEAR(front.y(), 0, 1e-12);
}

TEST(PoseBody, FeetStayOnTheFloorWhenTheKneesBend) {
  const BodyShape shape = body_shape({});
  JointAngles a{};
  a[kRKneeFlex] = a[kLKneeFlex] = 40 * kDeg;
  a[kRHipFlex] = a[kLHipFlex] = 20 * kDeg;
  a[kRAnkleFlex] = a[kLAnkleFlex] = 20 * kDeg;
  const Eigen::RowVectorXd bent = pose_body(shape, a, {});
  const Eigen::RowVectorXd upright = pose_body(shape, JointAngles{}, {});
  double lowest = 1e9;
  for (const char* foot : {"RHEE", "RTOE", "RMT5", "LHEE", "LTOE", "LMT5"})
    lowest = std::min(lowest, marker(bent, foot).z());
  EXPECT_NEAR(lowest, shape.foot_height, 1e-12);
  EXPECT_NEAR(shape.foot_height, 0.03, 1e-12);
  // ... so the waist comes down.
  EXPECT_LT(waist_centre(bent).z(), waist_centre(upright).z() - 0.03);
}

}  // namespace
}  // namespace keypose
