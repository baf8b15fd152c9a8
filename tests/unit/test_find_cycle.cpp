#include "core/lowdim/find_cycle.h"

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
  for (const Take& take : dance->performers) d.positions.push_back(prepare_body_motion(take)->positions);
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

TEST(FindCycle, RejectsTooFewOrUnorderedKeyposes) {
  const MatrixRX p = MatrixRX::Random(100, 99);
  EXPECT_EQ(find_cycle(p, {10, 20, 30}).error().code, ErrorCode::kNotEnoughData);
  EXPECT_EQ(find_cycle(p, {10, 5, 30, 40}).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(find_cycle(p, {10, 20, 30, 400}).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
