#include "core/rhythm/onset_strength.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(OnsetComponent, FollowsEquations21And22) {
  // Frames t-1, t, t+1 (rows) over three bins.
  MatrixRXf p(4, 3);
  p << 1, 1, 1,   // t = 0
      1, 1, 1,    // t = 1
      3, 1, 0.5,  // t = 2: bin 0 rises, bin 1 stays, bin 2 falls
      4, 2, 2;    // t = 3
  const std::vector<double> d = onset_component(p, 0, 2);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0], 0);  // no previous frame
  EXPECT_EQ(d[3], 0);  // no next frame
  // t = 2: bin 0: min(3,4) >= PrevPow 1 -> 4 − 1 = 3; bin 1: min(1,2) = 1 >= 1 -> 2 − 1 = 1;
  // bin 2: min(0.5, 2) < 1 -> 0.
  EXPECT_DOUBLE_EQ(d[2], 4.0);
  // t = 1: bin 0: min(1,3) = 1 >= 1 -> 3 − 1 = 2; bin 1: 1 − 1 = 0; bin 2: min(1, .5) < 1 -> 0.
  EXPECT_DOUBLE_EQ(d[1], 2.0);
}

TEST(OnsetComponent, PrevPowLooksAtTheNeighbouringBins) {
  MatrixRXf p(3, 3);
  p << 0, 5, 0,  // a loud bin 1 before ...
      3, 0, 0,   // ... moves to bin 0: not an onset, the power only glided by one bin
      3, 0, 0;
  EXPECT_DOUBLE_EQ(onset_component(p, 0, 2)[1], 0.0);
  EXPECT_DOUBLE_EQ(onset_component(p, 0, 0)[1], 0.0);
  p(0, 1) = 1;  // a quieter neighbour: the rise above it counts
  EXPECT_DOUBLE_EQ(onset_component(p, 0, 0)[1], 2.0);
}

AudioSignal click_train(double rate, double seconds, const std::vector<double>& times) {
  AudioSignal a;
  a.sample_rate = rate;
  a.samples.assign(static_cast<size_t>(rate * seconds), 0.0f);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0, 1);
  for (double t : times) {
    const size_t start = static_cast<size_t>(t * rate);
    for (size_t i = 0; i < static_cast<size_t>(0.03 * rate) && start + i < a.samples.size(); ++i)
      a.samples[start + i] += 0.3f * noise(rng) * std::exp(-static_cast<float>(i) / (0.008f * rate));
  }
  return a;
}

TEST(OnsetStrength, PeaksAtEveryClickAndIsQuietBetween) {
  std::vector<double> times;
  for (double t = 0.5; t < 4.0; t += 0.37) times.push_back(t);
  const auto curve = onset_strength(click_train(44100, 4.0, times));
  ASSERT_TRUE(curve.ok());
  EXPECT_NEAR(curve->frame_rate, 11025.0 / 128, 1e-9);
  for (double t : times) {
    const int c = static_cast<int>(std::round(t * curve->frame_rate));
    int arg = c - 5;
    for (int f = c - 5; f <= c + 5; ++f)
      if (curve->values[f] > curve->values[arg]) arg = f;
    // The strongest rise is at the click (within 20 ms: the window is centred, the rise comes just before).
    EXPECT_NEAR(arg / curve->frame_rate, t, 0.02) << t;
    // Halfway between clicks nothing rises.
    const int mid = static_cast<int>(std::round((t + 0.185) * curve->frame_rate));
    EXPECT_LT(curve->values[mid], 0.01 * curve->values[arg]) << t;
  }
}

// The default compression is close to log power: a rise counts by its ratio, so the same music 40 dB quieter
// gives nearly the same curve up to scale (an offbeat quiet guitar counts as much as a loud drum).
TEST(OnsetStrength, ALevelChangeOf40DbHardlyChangesTheCurvesShape) {
  std::vector<double> times;
  for (double t = 0.3; t < 5.0; t += 0.41) times.push_back(t);
  AudioSignal loud = click_train(22050, 5.0, times);
  std::mt19937 rng(9);
  std::normal_distribution<float> hiss(0, 1e-3f);  // a noise floor, so that quiet is not digital silence
  for (float& x : loud.samples) x += hiss(rng);
  AudioSignal quiet = loud;
  for (float& x : quiet.samples) x *= 0.01f;
  const auto a = onset_strength(loud), b = onset_strength(quiet);
  ASSERT_TRUE(a.ok() && b.ok());
  double ab = 0, aa = 0, bb = 0;
  for (size_t i = 0; i < a->values.size(); ++i) {
    ab += a->values[i] * b->values[i];
    aa += a->values[i] * a->values[i];
    bb += b->values[i] * b->values[i];
  }
  EXPECT_GT(ab / std::sqrt(aa * bb), 0.9);  // cosine similarity of the two curves
  // With the old, gentler compression (gain 1e4) the quiet copy's clicks nearly vanish into the floor:
  // the test above is not true of every compression.
  OnsetStrengthOptions gentle;
  gentle.log_gain = 1e4;
  const auto g_loud = onset_strength(loud, gentle), g_quiet = onset_strength(quiet, gentle);
  ASSERT_TRUE(g_loud.ok() && g_quiet.ok());
  const double peak_loud = *std::max_element(g_loud->values.begin(), g_loud->values.end());
  const double peak_quiet = *std::max_element(g_quiet->values.begin(), g_quiet->values.end());
  const double peak_a = *std::max_element(a->values.begin(), a->values.end());
  const double peak_b = *std::max_element(b->values.begin(), b->values.end());
  EXPECT_GT(peak_b / peak_a, 2 * peak_quiet / peak_loud);
}

TEST(OnsetStrength, SilenceGivesZerosAndNoNaN) {
  AudioSignal silent;
  silent.sample_rate = 22050;
  silent.samples.assign(22050, 0.0f);
  const auto curve = onset_strength(silent);
  ASSERT_TRUE(curve.ok());
  EXPECT_EQ(curve->values.size(), 1u + 11025 / 128);
  for (double v : curve->values) EXPECT_EQ(v, 0.0);
  ASSERT_EQ(curve->low_band.size(), curve->values.size());
  for (double v : curve->low_band) EXPECT_EQ(v, 0.0);
}

TEST(OnsetStrength, RawPowerOptionAndErrors) {
  auto audio = click_train(11025, 2.0, {0.5, 1.0, 1.5});
  OnsetStrengthOptions raw;
  raw.log_gain = 0;
  const auto curve = onset_strength(audio, raw);
  ASSERT_TRUE(curve.ok());
  EXPECT_NEAR(curve->frame_rate, 11025.0 / 128, 1e-9);  // no decimation at the analysis rate
  EXPECT_GT(*std::max_element(curve->values.begin(), curve->values.end()), 0.0);
  OnsetStrengthOptions bad;
  bad.max_hz = 10;
  EXPECT_EQ(onset_strength(audio, bad).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(onset_strength(AudioSignal{}).error().code, ErrorCode::kEmptyInput);
}

}  // namespace
}  // namespace keypose
