#include "core/rhythm/beat_scores.h"

#include <gtest/gtest.h>

namespace keypose {
namespace {

std::vector<double> grid(double start, double end, double step, double shift = 0) {
  std::vector<double> g;
  for (double t = start; t < end - 1e-9; t += step) g.push_back(t + shift);
  return g;
}

TEST(BeatScores, PerfectBeatsScoreOneEverywhere) {
  const auto ref = grid(1, 30, 0.5);
  const BeatScores s = beat_scores(ref, ref);
  EXPECT_DOUBLE_EQ(s.f_measure, 1);
  EXPECT_DOUBLE_EQ(s.cmlc, 1);
  EXPECT_DOUBLE_EQ(s.cmlt, 1);
  EXPECT_DOUBLE_EQ(s.amlt, 1);
  EXPECT_EQ(s.reference_count, 50);  // beats before 5 s are ignored: 5.0 .. 29.5
}

TEST(BeatScores, FMeasureWindowIsSeventyMillisecondsInclusive) {
  const auto ref = grid(5, 15, 0.5);
  EXPECT_DOUBLE_EQ(beat_scores(ref, grid(5, 15, 0.5, 0.069)).f_measure, 1);
  EXPECT_DOUBLE_EQ(beat_scores(ref, grid(5, 15, 0.5, 0.071)).f_measure, 0);
  // Half the beats missing: precision 1, recall 0.5, F = 2/3.
  const BeatScores half = beat_scores(ref, grid(5, 15, 1.0));
  EXPECT_DOUBLE_EQ(half.precision, 1);
  EXPECT_DOUBLE_EQ(half.recall, 0.5);
  EXPECT_NEAR(half.f_measure, 2.0 / 3, 1e-12);
  // Each annotation matches one estimate at most.
  std::vector<double> doubled;
  for (double t : ref) doubled.push_back(t), doubled.push_back(t + 0.01);
  EXPECT_NEAR(beat_scores(ref, doubled).precision, 0.5, 1e-12);
}

TEST(BeatScores, ContinuityAllowsOtherMetricalLevelsOnlyInAml) {
  const auto ref = grid(5, 35, 0.5);
  // Off-beat: F 0 and CMLt 0, but AMLt 1.
  const BeatScores off = beat_scores(ref, grid(5, 35, 0.5, 0.25));
  EXPECT_DOUBLE_EQ(off.f_measure, 0);
  EXPECT_DOUBLE_EQ(off.cmlt, 0);
  EXPECT_NEAR(off.amlt, 1, 0.02);
  // Double tempo: AMLt counts it.
  const BeatScores dbl = beat_scores(ref, grid(5, 35, 0.25));
  EXPECT_DOUBLE_EQ(dbl.cmlt, 0);
  EXPECT_NEAR(dbl.amlt, 1, 0.02);
  // Half tempo (the odd beats).
  const BeatScores half = beat_scores(ref, grid(5, 35, 1.0));
  EXPECT_DOUBLE_EQ(half.cmlt, 0);
  EXPECT_NEAR(half.amlt, 1, 0.02);
}

TEST(BeatScores, ContinuityBreaksAtAPhaseJump) {
  const auto ref = grid(5, 25, 0.5);  // 40 beats
  std::vector<double> est = ref;
  for (size_t i = 30; i < est.size(); ++i) est[i] += 0.25;  // last 10 beats in anti-phase
  const BeatScores s = beat_scores(ref, est);
  EXPECT_NEAR(s.cmlc, 30.0 / 40, 1e-12);
  EXPECT_NEAR(s.cmlt, 30.0 / 40, 1e-12);
  // A small timing error within 17.5 % of the interval (87 ms at 0.5 s) keeps continuity, F does not.
  const BeatScores late = beat_scores(ref, grid(5, 25, 0.5, 0.08));
  EXPECT_DOUBLE_EQ(late.cmlt, 1);
  EXPECT_DOUBLE_EQ(late.f_measure, 0);
}

TEST(BeatScores, EmptyListsScoreZero) {
  EXPECT_DOUBLE_EQ(beat_scores({}, grid(5, 10, 0.5)).f_measure, 0);
  EXPECT_DOUBLE_EQ(beat_scores(grid(5, 10, 0.5), {}).amlt, 0);
  EXPECT_DOUBLE_EQ(beat_scores(grid(0, 4, 0.5), grid(0, 4, 0.5)).f_measure, 0);  // all before 5 s
  BeatScoreOptions keep;
  keep.min_beat_time_s = 0;
  EXPECT_DOUBLE_EQ(beat_scores(grid(0, 4, 0.5), grid(0, 4, 0.5), keep).f_measure, 1);
}

TEST(TempoScores, FourPercentAndTheMetricalFactors) {
  EXPECT_TRUE(tempo_scores(87, 84).acc1);   // 3.6 %
  EXPECT_FALSE(tempo_scores(88, 84).acc1);  // 4.8 %
  EXPECT_FALSE(tempo_scores(168, 84).acc1);
  EXPECT_TRUE(tempo_scores(168, 84).acc2);   // double
  EXPECT_TRUE(tempo_scores(252, 84).acc2);   // triple
  EXPECT_TRUE(tempo_scores(42.5, 84).acc2);  // half
  EXPECT_TRUE(tempo_scores(28, 84).acc2);    // third
  EXPECT_FALSE(tempo_scores(126, 84).acc2);  // 3/2 is not allowed
  EXPECT_FALSE(tempo_scores(0, 84).acc2);
}

}  // namespace
}  // namespace keypose
