#include "core/body/label_markers_by_geometry.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/body/body_model.h"
#include "core/body/prepare_body_motion.h"

namespace keypose {
namespace {

// The rest pose as an unlabelled take: markers shuffled, named Channel1…, turned by `yaw` about the vertical,
// moved across the floor, scaled to `height_scale` and swaying a little from frame to frame.
struct Shuffled {
  Take take;
  std::vector<int> order;  // order[m]: the body marker that channel m is
};

Shuffled shuffled_rest_pose(double yaw, double height_scale, unsigned seed) {
  const BodyModel& model = body_model();
  Shuffled s;
  s.order.resize(kBodyMarkerCount);
  for (int b = 0; b < kBodyMarkerCount; ++b) s.order[b] = b;
  std::mt19937 random(seed);
  std::shuffle(s.order.begin(), s.order.end(), random);
  const int frames = 40;
  s.take.fps = 100;
  s.take.format = "c3d";
  s.take.positions.resize(frames, 3 * kBodyMarkerCount);
  s.take.valid = ValidityRX::Ones(frames, kBodyMarkerCount);
  for (int m = 0; m < kBodyMarkerCount; ++m) s.take.labels.push_back("Channel" + std::to_string(m + 1));
  std::normal_distribution<double> jitter(0, 0.01);
  for (int t = 0; t < frames; ++t) {
    const double a = yaw + 0.2 * std::sin(0.3 * t);
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int m = 0; m < kBodyMarkerCount; ++m) {
      const Eigen::Vector3d p = height_scale * (turn * model.markers[s.order[m]].rest) +
                                Eigen::Vector3d(1.5 + 0.01 * t, -0.7, 0) +
                                Eigen::Vector3d(jitter(random), jitter(random), 0);
      s.take.positions.block<1, 3>(t, 3 * m) = p.transpose().cast<float>();
    }
  }
  return s;
}

TEST(LabelMarkersByGeometry, LabelsEveryMarkerOfAShuffledTurnedRestPose) {
  for (double yaw : {0.0, 1.3, 3.0, -2.2}) {
    const Shuffled s = shuffled_rest_pose(yaw, 1.1, 7);
    auto labels = label_markers_by_geometry(s.take);
    ASSERT_TRUE(labels.ok()) << labels.error().message;
    int right = 0;
    for (int m = 0; m < kBodyMarkerCount; ++m) right += labels->marker[s.order[m]] == m;
    EXPECT_EQ(right, kBodyMarkerCount) << "yaw " << yaw;
    EXPECT_GT(*std::min_element(labels->confidence.begin(), labels->confidence.end()), 0.9) << "yaw " << yaw;
  }
}

TEST(LabelMarkersByGeometry, RefusesTooFewMarkers) {
  Shuffled s = shuffled_rest_pose(0, 1, 3);
  s.take.labels.resize(10);
  s.take.positions.conservativeResize(Eigen::NoChange, 30);
  s.take.valid.conservativeResize(Eigen::NoChange, 10);
  auto labels = label_markers_by_geometry(s.take);
  ASSERT_FALSE(labels.ok());
  EXPECT_EQ(labels.error().code, ErrorCode::kNotEnoughData);
}

TEST(LabelMarkersByGeometry, AnUnlabelledTakeOpensAsADancerWithTheGuessMarkedUnsure) {
  const Shuffled s = shuffled_rest_pose(0.8, 1.0, 11);
  auto motion = prepare_body_motion(s.take);
  ASSERT_TRUE(motion.ok()) << motion.error().message;
  const BodyMapping& mapping = motion->mapping;
  ASSERT_EQ(mapping.sources.size(), static_cast<std::size_t>(kBodyMarkerCount));
  for (int m = 0; m < kBodyMarkerCount; ++m) {
    EXPECT_EQ(mapping.sources[s.order[m]], s.take.labels[m]);
    EXPECT_LT(mapping.confidence[s.order[m]], 0.8) << "a guess is shown as unsure";
    EXPECT_GT(mapping.confidence[s.order[m]], 0.0);
  }
  EXPECT_NE(mapping.rig.find("guess"), std::string::npos) << mapping.rig;
}

}  // namespace
}  // namespace keypose
