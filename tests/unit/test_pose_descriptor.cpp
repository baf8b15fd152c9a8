#include "core/archive/pose_descriptor.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "core/body/body_model.h"
#include "core/body/prepare_body_motion.h"
#include "core/synth/synthesize_dance.h"
#include "support/test_data.h"

namespace keypose {
namespace {

Eigen::Map<const Eigen::VectorXf> as_vector(const PoseDescriptor& d) {
  return {d.data(), kPoseDescriptorSize};
}

// The demo's first performer, prepared as the app prepares a take.
BodyMotion demo_motion() {
  SynthOptions o;
  o.performers = 1;
  o.cycles = 1;
  auto dance = synthesize_dance(o);
  EXPECT_TRUE(dance.ok());
  auto motion = prepare_body_motion(dance->performers.front());
  EXPECT_TRUE(motion.ok());
  return *motion;
}

// Every marker turned about the vertical by yaw, scaled about the origin by scale and moved by shift.
BodyMotion moved(const BodyMotion& motion, double yaw, double scale, const Eigen::Vector3d& shift) {
  BodyMotion out = motion;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int f = 0; f < out.positions.rows(); ++f)
    for (int m = 0; m < kBodyMarkerCount; ++m) {
      const Eigen::Vector3d p = motion.positions.block<1, 3>(f, 3 * m).cast<double>().transpose();
      out.positions.block<1, 3>(f, 3 * m) = (scale * (r * p) + shift).transpose().cast<float>();
    }
  out.mapping.height_m = motion.mapping.height_m * scale;
  return out;
}

// The take's mirror image: x negated and every left marker swapped with its right one (LTHI stays).
BodyMotion mirrored(const BodyMotion& motion) {
  const BodyModel& model = body_model();
  BodyMotion out = motion;
  for (int m = 0; m < kBodyMarkerCount; ++m) {
    std::string name = model.markers[m].name;
    if ((name[0] == 'L' || name[0] == 'R') &&
        model.index_of((name[0] == 'L' ? "R" : "L") + name.substr(1)) >= 0)
      name = (name[0] == 'L' ? "R" : "L") + name.substr(1);
    const int from = model.index_of(name);
    for (int f = 0; f < motion.positions.rows(); ++f) {
      out.positions(f, 3 * m) = -motion.positions(f, 3 * from);
      out.positions(f, 3 * m + 1) = motion.positions(f, 3 * from + 1);
      out.positions(f, 3 * m + 2) = motion.positions(f, 3 * from + 2);
    }
  }
  return out;
}

TEST(PoseDescriptor, IsTheSameWhereverTheDancerStandsFacesAndHowTallTheyAre) {
  const BodyMotion motion = demo_motion();
  const BodyMotion other = moved(motion, 2.1, 0.8, Eigen::Vector3d(3.0, -1.5, 0.2));
  for (int frame : {0, 200, 900}) {
    const PoseDescriptor a = pose_descriptor(motion, frame, pose_descriptor_body_height(motion));
    const PoseDescriptor b = pose_descriptor(other, frame, pose_descriptor_body_height(other));
    EXPECT_EIGEN_NEAR(as_vector(a), as_vector(b), 1e-5);
  }
}

TEST(PoseDescriptor, KeepsTheTrunksLeanThatTheBodyFrameWouldTakeOut) {
  // A pitch about the performer's side axis is not a facing: the descriptor must change.
  const BodyMotion motion = demo_motion();
  BodyMotion leaning = motion;
  const Eigen::Matrix3d pitch = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (int m = 0; m < kBodyMarkerCount; ++m) {
    const Eigen::Vector3d p = motion.positions.block<1, 3>(0, 3 * m).cast<double>().transpose();
    leaning.positions.block<1, 3>(0, 3 * m) = (pitch * p).transpose().cast<float>();
  }
  const double h = pose_descriptor_body_height(motion);
  const double d =
      (as_vector(pose_descriptor(motion, 0, h)) - as_vector(pose_descriptor(leaning, 0, h))).norm();
  EXPECT_GT(d, 0.1) << "descriptor distance of a 23 degree lean";
}

TEST(PoseDescriptor, MirroredDescriptorIsTheDescriptorOfTheMirroredTake) {
  const BodyMotion motion = demo_motion();
  const BodyMotion mirror = mirrored(motion);
  const double h = pose_descriptor_body_height(motion);
  for (int frame : {100, 500}) {
    const PoseDescriptor of_mirror = pose_descriptor(mirror, frame, h);
    const PoseDescriptor mirror_of = mirror_pose_descriptor(pose_descriptor(motion, frame, h));
    EXPECT_EIGEN_NEAR(as_vector(of_mirror), as_vector(mirror_of), 1e-5);
  }
}

TEST(PoseDescriptor, MirroringTwiceGivesThePoseBackAndOnceDoesNot) {
  const BodyMotion motion = demo_motion();
  const PoseDescriptor d = pose_descriptor(motion, 300, pose_descriptor_body_height(motion));
  EXPECT_EIGEN_NEAR(as_vector(mirror_pose_descriptor(mirror_pose_descriptor(d))), as_vector(d), 0.0);
  // The demo's keyposes are not left/right symmetric: a mirror is another pose.
  EXPECT_GT((as_vector(mirror_pose_descriptor(d)) - as_vector(d)).norm(), 0.01);
}

TEST(PoseDescriptor, LeavesOutTheThighMarkerWithoutACounterpartAndPairsTheRest) {
  const BodyModel& model = body_model();
  const auto& markers = pose_descriptor_markers();
  const auto& partner = pose_descriptor_mirror_slots();
  for (int s = 0; s < kPoseDescriptorMarkers; ++s) {
    EXPECT_NE(model.markers[markers[s]].name, "LTHI");
    EXPECT_EQ(partner[partner[s]], s);
  }
  int lwra = -1, c7 = -1;
  for (int s = 0; s < kPoseDescriptorMarkers; ++s) {
    if (model.markers[markers[s]].name == "LWRA") lwra = s;
    if (model.markers[markers[s]].name == "C7") c7 = s;
  }
  ASSERT_GE(lwra, 0);
  ASSERT_GE(c7, 0);
  EXPECT_EQ(model.markers[markers[partner[lwra]]].name, "RWRA");
  EXPECT_EQ(partner[c7], c7);
}

}  // namespace
}  // namespace keypose
