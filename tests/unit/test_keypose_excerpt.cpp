// The stimulus excerpt of a take that need not repeat: first keypose to the N-th, the whole take with fewer
// than two keyposes; and prepare_comparison uses it instead of find_cycle when asked.
#include "core/lowdim/keypose_excerpt.h"

#include <gtest/gtest.h>

#include "core/lowdim/compare_prototypes.h"
#include "core/lowdim/prepare_comparison.h"

namespace keypose {
namespace {

TEST(KeyposeExcerpt, SpansFromTheFirstKeyposeToTheNthOrAsManyAsThereAre) {
  const std::vector<int> frames = {12, 40, 75, 110, 160, 200, 260};
  const CycleRange five = keypose_excerpt(frames, 300, 5);
  EXPECT_EQ(five.start_frame, 12);
  EXPECT_EQ(five.end_frame, 160);
  const CycleRange all = keypose_excerpt({12, 40, 75}, 300, 5);
  EXPECT_EQ(all.start_frame, 12);
  EXPECT_EQ(all.end_frame, 75);
  const CycleRange whole = keypose_excerpt({12}, 300, 5);
  EXPECT_EQ(whole.start_frame, 0);
  EXPECT_EQ(whole.end_frame, 299);
}

TEST(KeyposeExcerpt, PrepareComparisonTakesTheExcerptInsteadOfSearchingForACycle) {
  LowDimTake take;
  take.positions = MatrixRX::Zero(300, 99);
  for (int f = 0; f < 300; ++f)
    for (int c = 0; c < 99; ++c) take.positions(f, c) = 0.01 * ((c % 3 == 2) ? 10 : 1) + 0.001 * f * (c % 7);
  take.keypose_frames = {12, 40, 75, 110, 160, 200, 260};
  take.excerpt_keyposes = 5;
  auto prepared = prepare_comparison({take, take});
  ASSERT_TRUE(prepared) << prepared.error().message;
  EXPECT_EQ(prepared->takes[0].cycle.start_frame, 12);
  EXPECT_EQ(prepared->takes[0].cycle.end_frame, 160);
  EXPECT_EQ(prepared->takes[0].cycle_period, 0);  // not find_cycle's
}

// The one rule for a take that does not repeat: without a marked cycle or an asked excerpt, find_cycle's
// refusal turns into the excerpt of LowDimOptions::excerpt_without_cycle keyposes, said in cycle_source;
// switched off (0), the refusal stands.
TEST(KeyposeExcerpt, ATakeThatDoesNotRepeatGetsTheExcerptUnlessTheRuleIsSwitchedOff) {
  LowDimTake take;
  take.positions = MatrixRX::Zero(300, 99);
  for (int f = 0; f < 300; ++f)
    for (int c = 0; c < 99; ++c) take.positions(f, c) = 0.01 * ((c % 3 == 2) ? 10 : 1) + 0.001 * f * (c % 7);
  take.keypose_frames = {12, 40, 75, 110, 160, 200, 260};
  ASSERT_FALSE(find_cycle(take.positions, take.keypose_frames).ok());  // the premise: no repeat
  LowDimOptions options;
  options.excerpt_without_cycle = 3;
  auto prepared = prepare_comparison({take, take}, options);
  ASSERT_TRUE(prepared) << prepared.error().message;
  EXPECT_EQ(prepared->takes[0].cycle_source, CycleSource::kExcerpt);
  EXPECT_EQ(prepared->takes[0].cycle.start_frame, 12);
  EXPECT_EQ(prepared->takes[0].cycle.end_frame, 75);
  options.excerpt_without_cycle = 0;
  auto refused = prepare_comparison({take, take}, options);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, ErrorCode::kNotEnoughData);
}

}  // namespace
}  // namespace keypose
