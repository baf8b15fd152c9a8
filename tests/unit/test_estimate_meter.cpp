#include "core/rhythm/estimate_meter.h"
#include "core/rhythm/meter_from_motion.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace keypose {
namespace {

// Accents of `bars` bars with the given pattern (one value per beat of the bar), starting `skip` beats into
// the first bar (a pickup), plus Gaussian noise.
std::vector<double> accents(const std::vector<double>& pattern, int bars, int skip, double noise,
                            unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0, noise);
  std::vector<double> out;
  const int m = static_cast<int>(pattern.size());
  for (int i = skip; i < bars * m; ++i) out.push_back(pattern[i % m] + gauss(rng));
  return out;
}

TEST(EstimateMeter, AStrongFirstOfThreeIsAWaltzWithItsDownbeat) {
  // Pickup of one beat: beats 0 is count 3, so the first downbeat is beat 1.
  auto m = estimate_meter(accents({1, -0.5, -0.5}, 20, 2, 0.3));
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->beats_per_bar, 3);
  EXPECT_EQ(m->downbeat_phase, 1);
  EXPECT_GT(m->confidence, 0.5);
}

TEST(EstimateMeter, AStrongFirstOfFourIsFourFour) {
  auto m = estimate_meter(accents({1.5, -0.5, 0, -0.5}, 16, 0, 0.3));
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->beats_per_bar, 4);
  EXPECT_EQ(m->downbeat_phase, 0);
  EXPECT_GT(m->confidence, 0.5);
}

TEST(EstimateMeter, PlainAlternationIsCountedInFours) {
  // Strong, weak, strong, weak: 2 and 4 both fit; 4 is how ballroom and pop are counted.
  auto m = estimate_meter(accents({1, -1}, 32, 1, 0.3));
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->beats_per_bar, 4);
  EXPECT_EQ(m->downbeat_phase % 2, 1);  // a strong beat
}

TEST(EstimateMeter, AlternationIsTwoWhenNotFoldedIntoFours) {
  MeterOptions options;
  options.duple_in_fours = false;
  auto m = estimate_meter(accents({1, -1}, 32, 0, 0.3), options);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->beats_per_bar, 2);
  EXPECT_EQ(m->downbeat_phase, 0);
}

TEST(EstimateMeter, NoAccentPatternGivesLowConfidence) {
  auto m = estimate_meter(accents({0}, 60, 0, 1.0, 11));
  ASSERT_TRUE(m.ok());
  EXPECT_LT(m->confidence, 0.6);
}

TEST(EstimateMeter, TooFewBeatsGiveTheDefaultWithNoConfidence) {
  auto m = estimate_meter(std::vector<double>{1, 0, 0, 1, 0});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->beats_per_bar, 4);
  EXPECT_EQ(m->downbeat_phase, 0);
  EXPECT_EQ(m->confidence, 0);
  EXPECT_TRUE(m->candidates.empty());
}

TEST(EstimateMeter, ANonFiniteAccentIsAClearError) {
  auto m = estimate_meter(std::vector<double>(20, NAN));
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(m.error().message.find("beat 1"), std::string::npos);
}

TEST(EstimateMeter, ABarLengthOutOfRangeIsRefused) {
  MeterOptions options;
  options.candidates = {1};
  EXPECT_FALSE(estimate_meter(std::vector<double>(20, 0.0), options).ok());
}

TEST(BeatAccents, TheBassOnTheFirstOfThreeAccentsIt) {
  // 100 frames/s, beats every 0.5 s; the bass band has onsets on every third beat, the upper band on the
  // others.
  OnsetCurve onset;
  onset.frame_rate = 100;
  std::vector<double> beats;
  for (int b = 0; b < 30; ++b) beats.push_back(0.25 + 0.5 * b);
  onset.values.assign(1600, 0.0);
  onset.low_band.assign(1600, 0.0);
  for (int b = 0; b < 30; ++b) {
    const int f = static_cast<int>(std::round(beats[b] * 100));
    if (b % 3 == 0)
      onset.low_band[f] = onset.values[f] = 2;
    else
      onset.values[f] = 1;
  }
  auto a = beat_accents(onset, beats);
  ASSERT_TRUE(a.ok()) << a.error().message;
  ASSERT_EQ(a->size(), beats.size());
  for (int b = 0; b < 30; ++b) {
    if (b % 3 == 0)
      EXPECT_GT((*a)[b], 0) << b;
    else
      EXPECT_LT((*a)[b], 0) << b;
  }
  auto m = estimate_meter(onset, beats);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->beats_per_bar, 3);
  EXPECT_EQ(m->downbeat_phase, 0);
}

TEST(BeatAccents, BeatsOutOfOrderAreAClearError) {
  OnsetCurve onset;
  onset.frame_rate = 100;
  onset.values.assign(100, 1.0);
  auto a = beat_accents(onset, {0.1, 0.5, 0.4});
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(a.error().message.find("beat 3"), std::string::npos);
}

}  // namespace
}  // namespace keypose

namespace keypose {
namespace {

TEST(EstimateMeter, AFixedBarLengthKeepsItAndFindsItsDownbeat) {
  MeterOptions options;
  options.fixed_beats_per_bar = 3;
  // A 4/4 pattern forced into threes: still three, with some phase; and a waltz forced into threes keeps its
  // own.
  auto forced = estimate_meter(accents({1.5, -0.5, 0, -0.5}, 16, 0, 0.3), options);
  ASSERT_TRUE(forced.ok());
  EXPECT_EQ(forced->beats_per_bar, 3);
  auto waltz = estimate_meter(accents({1, -0.5, -0.5}, 20, 1, 0.3), options);
  ASSERT_TRUE(waltz.ok());
  EXPECT_EQ(waltz->beats_per_bar, 3);
  EXPECT_EQ(waltz->downbeat_phase, 2);
}

TEST(EstimateMeter, BelowTheLeastConfidenceItIsTheDefaultBarLength) {
  MeterOptions options;
  options.min_confidence = 0.99;
  auto m = estimate_meter(accents({1, -0.5, -0.5}, 20, 0, 0.8), options);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->beats_per_bar, 4);
  EXPECT_LT(m->confidence, 0.99);
}

TEST(MeterFromMotion, EveryThirdDeeperStopIsAWaltz) {
  // Energy dipping every 0.5 s, to 0 on every third stop and to 0.4 on the others, at 50 fps for 30 s.
  EnergyCurves energy;
  energy.fps = 50;
  std::vector<double> beats;
  for (int b = 0; b < 60; ++b) beats.push_back(0.5 * b + 0.25);
  for (int f = 0; f < 1500; ++f) {
    const double t = f / 50.0;
    const int b = std::min(59, static_cast<int>(t / 0.5));
    const double depth = b % 3 == 0 ? 0.0 : 0.4;
    const double s = std::sin(M_PI * (t - 0.5 * b - 0.25) / 0.5);
    energy.global.push_back(depth + (1 - depth) * s * s);
  }
  energy.local = energy.global;
  auto m = meter_from_motion(energy, beats);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->beats_per_bar, 3);
  EXPECT_EQ(m->downbeat_phase, 0);
  EXPECT_GE(m->confidence, 0.5);
}

TEST(MeterFromMotion, NoFramesIsAClearError) {
  auto m = meter_from_motion(EnergyCurves{}, {0.5, 1.0, 1.5});
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().code, ErrorCode::kEmptyInput);
}

}  // namespace
}  // namespace keypose
