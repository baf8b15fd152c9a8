#include "core/archive/nearest_poses.h"

#include <gtest/gtest.h>

#include "core/body/body_model.h"
#include "core/body/prepare_body_motion.h"
#include "core/synth/synthesize_dance.h"

namespace keypose {
namespace {

// The demo's first performer's descriptors at its true keyposes (one cycle of 8 poses, repeated).
struct DemoPoses {
  std::vector<PoseDescriptor> descriptors;
  std::vector<int> ids;  // the choreography's keypose of each
};

DemoPoses demo_poses() {
  SynthOptions o;
  o.performers = 1;
  o.cycles = 3;
  auto dance = synthesize_dance(o);
  EXPECT_TRUE(dance.ok());
  auto motion = prepare_body_motion(dance->performers.front());
  EXPECT_TRUE(motion.ok());
  const auto& truth = dance->truth.performers.front();
  DemoPoses out;
  for (std::size_t j = 0; j < truth.keypose_frames.size(); ++j) {
    out.descriptors.push_back(
        pose_descriptor(*motion, truth.keypose_frames[j], pose_descriptor_body_height(*motion)));
    out.ids.push_back(truth.keypose_ids[j]);
  }
  return out;
}

TEST(NearestPoses, TheSameChoreographyKeyposeInAnotherCycleIsNearestAfterItself) {
  const DemoPoses poses = demo_poses();
  int right = 0, asked = 0;
  for (std::size_t q = 0; q < 8; ++q) {
    NearestPoseOptions options;
    options.k = 2;
    const auto matches = nearest_poses(poses.descriptors[q], poses.descriptors, options);
    ASSERT_EQ(matches.size(), 2u);
    EXPECT_EQ(matches[0].index, static_cast<int>(q));
    EXPECT_EQ(matches[0].distance, 0.0);
    ++asked;
    if (poses.ids[matches[1].index] == poses.ids[q]) ++right;
  }
  EXPECT_EQ(right, asked);
}

TEST(NearestPoses, AMirroredPoseIsFoundOnlyWhenMirrorIsAsked) {
  const DemoPoses poses = demo_poses();
  const PoseDescriptor query = mirror_pose_descriptor(poses.descriptors[3]);
  NearestPoseOptions options;
  options.k = 1;
  const auto plain = nearest_poses(query, poses.descriptors, options);
  options.mirror = true;
  const auto with_mirror = nearest_poses(query, poses.descriptors, options);
  ASSERT_EQ(with_mirror.size(), 1u);
  EXPECT_EQ(with_mirror[0].index, 3);
  EXPECT_TRUE(with_mirror[0].mirrored);
  EXPECT_NEAR(with_mirror[0].distance, 0.0, 1e-6);
  EXPECT_GT(plain[0].distance, 0.01);
}

TEST(NearestPoses, UpperAndLowerBodySplitTheSlotsByTheWaist) {
  const auto upper = pose_region_slots(PoseRegion::kUpperBody);
  const auto lower = pose_region_slots(PoseRegion::kLowerBody);
  const auto& markers = pose_descriptor_markers();
  int upper_count = 0;
  for (int s = 0; s < kPoseDescriptorMarkers; ++s) {
    EXPECT_NE(upper[s], lower[s]);
    const std::string& name = body_model().markers[markers[s]].name;
    if (name == "LWRA" || name == "C7" || name == "LFHD") EXPECT_TRUE(upper[s]) << name;
    if (name == "RANK" || name == "LFWT" || name == "LTOE") EXPECT_TRUE(lower[s]) << name;
    upper_count += upper[s];
  }
  EXPECT_EQ(upper_count, 18);  // 4 head, 4 trunk, 2 shoulders, 8 arm and hand markers
}

TEST(NearestPoses, ALowerBodySearchIgnoresTheArms) {
  const DemoPoses poses = demo_poses();
  PoseDescriptor query = poses.descriptors[2];
  const auto upper = pose_region_slots(PoseRegion::kUpperBody);
  for (int s = 0; s < kPoseDescriptorMarkers; ++s)
    if (upper[s]) query[3 * s + 2] += 0.3f;  // everything above the waist raised by a third of a height
  NearestPoseOptions options;
  options.k = 1;
  options.region = PoseRegion::kLowerBody;
  const auto matches = nearest_poses(query, poses.descriptors, options);
  ASSERT_EQ(matches.size(), 1u);
  EXPECT_EQ(matches[0].index, 2);
  EXPECT_NEAR(matches[0].distance, 0.0, 1e-6);
}

TEST(NearestPoses, KLargerThanTheCandidatesGivesThemAllAndZeroGivesNone) {
  const DemoPoses poses = demo_poses();
  NearestPoseOptions options;
  options.k = 1000;
  EXPECT_EQ(nearest_poses(poses.descriptors[0], poses.descriptors, options).size(), poses.descriptors.size());
  options.k = 0;
  EXPECT_TRUE(nearest_poses(poses.descriptors[0], poses.descriptors, options).empty());
}

}  // namespace
}  // namespace keypose
