#include "core/rhythm/estimate_tempo.h"

#include <cmath>

#include <gtest/gtest.h>

namespace keypose {
namespace {

// Narrow pulses of the given heights, repeating every period_s (heights cycle: accents).
std::vector<double> pulses(double rate, double seconds, double period_s, const std::vector<double>& heights,
                           double phase_s = 0.1) {
  std::vector<double> c(static_cast<size_t>(rate * seconds), 0.0);
  int k = 0;
  for (double t = phase_s; t < seconds; t += period_s, ++k) {
    const double centre = t * rate;
    for (int i = static_cast<int>(centre) - 3; i <= static_cast<int>(centre) + 3; ++i)
      if (i >= 0 && i < static_cast<int>(c.size()))
        c[i] += heights[k % heights.size()] * std::exp(-0.5 * std::pow((i - centre) / 1.0, 2));
  }
  return c;
}

TEST(EstimateTempo, FindsThePeriodOfAPulseTrainToAFractionOfAFrame) {
  const double rate = 86.13;
  // (A plain click train at 170 BPM fits 85 BPM as well and the prior at 120 cannot tell them apart.)
  for (double bpm : {72.0, 95.0, 120.0, 133.0, 150.0}) {
    const auto t = estimate_tempo(pulses(rate, 30, 60 / bpm, {1.0}), rate);
    ASSERT_TRUE(t.ok()) << t.error().message;
    EXPECT_NEAR(t->bpm, bpm, 0.01 * bpm) << bpm;
    EXPECT_NEAR(t->period_frames, 60 / bpm * rate, 0.3) << bpm;
    ASSERT_FALSE(t->candidates.empty());
    EXPECT_DOUBLE_EQ(t->candidates[0].score, 1.0);
    EXPECT_DOUBLE_EQ(t->candidates[0].bpm, t->bpm);
    for (size_t i = 1; i < t->candidates.size(); ++i)
      EXPECT_LE(t->candidates[i].score, t->candidates[i - 1].score);
  }
}

TEST(EstimateTempo, WeakEighthsBetweenBeatsDoNotDoubleTheTempo) {
  const double rate = 100;
  // Beats at 80 BPM (0.75 s) with eighth notes at 0.4 of their height in between.
  const auto t = estimate_tempo(pulses(rate, 30, 0.375, {1.0, 0.4}), rate);
  ASSERT_TRUE(t.ok());
  EXPECT_NEAR(t->bpm, 80, 1);
  // The double tempo is still offered as a candidate.
  bool has_double = false;
  for (const auto& c : t->candidates) has_double = has_double || std::abs(c.bpm - 160) < 3;
  EXPECT_TRUE(has_double);
}

TEST(EstimateTempo, AccentedDupleBarDoesNotHalveTheTempo) {
  // 120 BPM with every other beat twice as strong (a 2/4 bar): the beat, not the bar, is the tempo.
  const double rate = 100;
  const auto t = estimate_tempo(pulses(rate, 30, 0.5, {1.0, 0.5}), rate);
  ASSERT_TRUE(t.ok());
  EXPECT_NEAR(t->bpm, 120, 1.2);
}

TEST(EstimateTempo, ThePriorDecidesBetweenEquallyGoodOctaves) {
  const double rate = 100;
  const auto curve = pulses(rate, 40, 0.3, {1.0});  // 200 BPM clicks: 100 BPM fits as well
  TempoOptions slow;
  slow.prior_bpm = 90;
  TempoOptions fast;
  fast.prior_bpm = 190;
  fast.max_bpm = 240;
  const auto a = estimate_tempo(curve, rate, slow);
  const auto b = estimate_tempo(curve, rate, fast);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NEAR(a->bpm, 100, 1.5);
  EXPECT_NEAR(b->bpm, 200, 3);
}

TEST(EstimateTempo, StaysInsideTheRange) {
  const double rate = 100;
  TempoOptions o;
  o.min_bpm = 100;
  o.max_bpm = 150;
  const auto t = estimate_tempo(pulses(rate, 30, 60.0 / 80, {1.0}), rate, o);  // 80 BPM: out of range
  ASSERT_TRUE(t.ok());
  EXPECT_GE(t->bpm, 100);
  EXPECT_LE(t->bpm, 150);
  EXPECT_NEAR(t->bpm, 120, 2);  // 3/2 of the clicks' rate: the best in range is not 100 or 150
}

TEST(EstimateTempo, ErrorsForShortConstantOrBadInput) {
  EXPECT_EQ(estimate_tempo(std::vector<double>(100, 0.0), 100).error().code,
            ErrorCode::kNotEnoughData);  // 1 s
  EXPECT_EQ(estimate_tempo(std::vector<double>(3000, 2.0), 100).error().code, ErrorCode::kNotEnoughData);
  EXPECT_EQ(estimate_tempo(std::vector<double>(3000, 0.0), 0).error().code, ErrorCode::kInvalidArgument);
  TempoOptions o;
  o.min_bpm = 200;
  o.max_bpm = 100;
  EXPECT_EQ(estimate_tempo(pulses(100, 30, 0.5, {1.0}), 100, o).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
