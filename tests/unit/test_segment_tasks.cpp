// The task model's segmentation: keypose intervals with their position in the cycle, the cycle found from the
// keypose postures (lowdim/find_cycle) or given, or the tasks given by the user.
#include "core/style/segment_tasks.h"

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/synth/synthesize_dance.h"

namespace keypose {
namespace {

TEST(SegmentTasks, FindsTheDemoCycleAndMatchesTheTruthsTasks) {
  SynthOptions o;
  o.music = false;
  o.performers = 2;
  o.cycles = 3;
  o.keyposes_per_cycle = 6;
  auto dance = synthesize_dance(o);
  ASSERT_TRUE(dance.ok());
  for (int p = 0; p < 2; ++p) {
    auto motion = prepare_body_motion(dance->performers[p]);
    ASSERT_TRUE(motion.ok());
    const PerformerTruth& truth = dance->truth.performers[p];
    auto segments = segment_tasks(motion->positions.cast<double>(), truth.keypose_frames);
    ASSERT_TRUE(segments.ok()) << segments.error().message;
    ASSERT_EQ(segments->size(), truth.segments.size());
    for (size_t s = 0; s < segments->size(); ++s) {
      EXPECT_EQ((*segments)[s].start_frame, truth.segments[s].start_frame);
      EXPECT_EQ((*segments)[s].end_frame, truth.segments[s].end_frame);
      EXPECT_EQ((*segments)[s].task, truth.segments[s].task) << "segment " << s;
      EXPECT_EQ((*segments)[s].cycle, truth.segments[s].cycle) << "segment " << s;
    }
  }
}

TEST(SegmentTasks, GivenPeriodAndGivenTasks) {
  const MatrixRX p = MatrixRX::Zero(100, 99);
  const std::vector<int> kp = {0, 10, 20, 30, 40, 50, 60};
  SegmentTaskOptions o;
  o.period = 4;
  auto by_period = segment_tasks(p, kp, o);
  ASSERT_TRUE(by_period.ok());
  ASSERT_EQ(by_period->size(), 6u);
  EXPECT_EQ((*by_period)[5].task, 1);
  EXPECT_EQ((*by_period)[5].cycle, 1);
  EXPECT_EQ((*by_period)[5].start_frame, 50);
  EXPECT_EQ((*by_period)[5].end_frame, 60);

  SegmentTaskOptions user;
  user.tasks = {2, 0, 2, 1, 0, 2};
  auto given = segment_tasks(p, kp, user);
  ASSERT_TRUE(given.ok());
  EXPECT_EQ((*given)[2].task, 2);
  EXPECT_EQ((*given)[2].cycle, 1);  // the second segment of task 2
  EXPECT_EQ((*given)[5].cycle, 2);
  EXPECT_EQ((*given)[4].cycle, 1);
}

TEST(SegmentTasks, RejectsBadInput) {
  const MatrixRX p = MatrixRX::Zero(50, 99);
  EXPECT_EQ(segment_tasks(p, {3}).error().code, ErrorCode::kNotEnoughData);
  auto outside = segment_tasks(p, {0, 10, 60});
  ASSERT_FALSE(outside.ok());
  EXPECT_EQ(outside.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(outside.error().message.find("frame 60"), std::string::npos) << outside.error().message;
  EXPECT_EQ(segment_tasks(p, {0, 10, 10}).error().code, ErrorCode::kInvalidArgument);
  SegmentTaskOptions wrong;
  wrong.tasks = {0};
  EXPECT_EQ(segment_tasks(p, {0, 10, 20}, wrong).error().code, ErrorCode::kInvalidArgument);
  // Identical postures show no cycle.
  EXPECT_EQ(segment_tasks(p, {0, 10, 20, 30, 40}).error().code, ErrorCode::kNotEnoughData);
}

}  // namespace
}  // namespace keypose
