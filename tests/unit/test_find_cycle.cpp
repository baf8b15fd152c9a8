#include "core/lowdim/find_cycle.h"

#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/synth/synthesize_dance.h"

namespace keypose {
namespace {

struct Demo {
  std::vector<MatrixRX> positions;
  SynthTruth truth;
};

Demo demo(const SynthOptions& o) {
  auto dance = synthesize_dance(o);
  EXPECT_TRUE(dance.ok());
  Demo d{{}, dance->truth};
  for (const Take& take : dance->performers)
    d.positions.push_back(prepare_body_motion(take)->positions.cast<double>());
  return d;
}

TEST(FindCycle, FindsTheDemosEightKeyposeCycleForEveryPerformer) {
  SynthOptions o;
  o.music = false;
  const Demo d = demo(o);
  for (size_t p = 0; p < d.positions.size(); ++p) {
    const PerformerTruth& truth = d.truth.performers[p];
    auto cycles = find_cycle(d.positions[p], truth.keypose_frames);
    ASSERT_TRUE(cycles.ok()) << cycles.error().message;
    EXPECT_EQ(cycles->period, 8) << "performer " << p;
    EXPECT_LT(cycles->score, 0.3);
    // Non-multiples of the period repeat far worse.
    for (int q : {2, 3, 5, 7, 9}) EXPECT_GT(cycles->scores[q], cycles->score + 0.3) << "period " << q;
    ASSERT_EQ(cycles->cycles.size(), 4u);
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(cycles->cycles[c].start_frame, truth.cycle_start_frames[c]);
      EXPECT_EQ(cycles->cycles[c].end_frame, truth.cycle_start_frames[c + 1]);
      EXPECT_EQ(cycles->start_keyposes[c], 8 * c);
    }
  }
}

TEST(FindCycle, FindsOtherCycleLengths) {
  SynthOptions o;
  o.music = false;
  o.performers = 2;
  o.keyposes_per_cycle = 5;
  o.cycles = 3;
  const Demo d = demo(o);
  auto cycles = find_cycle(d.positions[1], d.truth.performers[1].keypose_frames);
  ASSERT_TRUE(cycles.ok()) << cycles.error().message;
  EXPECT_EQ(cycles->period, 5);
  EXPECT_EQ(cycles->cycles.size(), 3u);
}

// One cycle of 8 distinct keyposes (9 with the return to the first): nothing repeats within half of it.
TEST(FindCycle, RefusesASequenceThatDoesNotRepeatAndAsksForAMarkedCycle) {
  SynthOptions o;
  o.music = false;
  o.performers = 1;
  o.cycles = 1;
  const Demo d = demo(o);
  const std::vector<int>& frames = d.truth.performers[0].keypose_frames;
  auto refused = find_cycle(d.positions[0], frames);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, ErrorCode::kNotEnoughData);
  EXPECT_NE(refused.error().message.find("do not repeat"), std::string::npos) << refused.error().message;
  EXPECT_NE(refused.error().message.find("mark the dance cycle"), std::string::npos);
  EXPECT_NE(refused.error().message.find("above 0.50"), std::string::npos);  // the threshold it applied
  CycleOptions never_refuse;
  never_refuse.max_score = 0;
  auto anyway = find_cycle(d.positions[0], frames, never_refuse);
  ASSERT_TRUE(anyway.ok());
  std::printf("one cycle of 8 keyposes: best period %d scores %.2f\n", anyway->period, anyway->score);
  EXPECT_GT(anyway->score, 0.5);
}

TEST(FindCycle, TheDemosCyclesScoreWellBelowTheRefusalThreshold) {
  SynthOptions o;
  o.music = false;
  const Demo d = demo(o);
  double worst = 0;
  for (size_t p = 0; p < d.positions.size(); ++p) {
    auto cycles = find_cycle(d.positions[p], d.truth.performers[p].keypose_frames);
    ASSERT_TRUE(cycles.ok()) << cycles.error().message;
    worst = std::max(worst, cycles->score);
  }
  std::printf("demo: worst cycle score %.2f (refused above %.2f)\n", worst, CycleOptions{}.max_score);
  EXPECT_LT(worst, CycleOptions{}.max_score / 1.5);
}

TEST(FindCycle, RejectsTooFewOrUnorderedKeyposes) {
  const MatrixRX p = MatrixRX::Random(100, 99);
  EXPECT_EQ(find_cycle(p, {10, 20, 30}).error().code, ErrorCode::kNotEnoughData);
  EXPECT_EQ(find_cycle(p, {10, 5, 30, 40}).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(find_cycle(p, {10, 20, 30, 400}).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
