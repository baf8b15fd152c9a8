#include "core/rhythm/track_beats_varying_tempo.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

namespace keypose {
namespace {

// Every beat within `frames` of its impulse, one beat per impulse.
void expect_on(const std::vector<int>& beats, const std::vector<int>& truth, int frames) {
  ASSERT_EQ(beats.size(), truth.size());
  for (size_t k = 0; k < truth.size(); ++k) EXPECT_LE(std::abs(beats[k] - truth[k]), frames) << "beat " << k;
}

// A curve with a bump (σ 1.5 frames, peak 1) at each of the given frames, zero elsewhere: an onset curve
// after track_beats' light smoothing.
std::vector<double> impulses(const std::vector<int>& frames, int length) {
  std::vector<double> curve(length, 0.0);
  for (int f : frames)
    for (int k = -4; k <= 4; ++k)
      if (f + k >= 0 && f + k < length) curve[f + k] = std::max(curve[f + k], std::exp(-0.5 * k * k / 2.25));
  return curve;
}

TEST(TrackBeatsVaryingTempo, ASteadyImpulseTrainIsFollowedExactly) {
  std::vector<int> truth;
  for (int f = 10; f < 1000; f += 40) truth.push_back(f);
  const auto path = track_beats_varying_tempo(impulses(truth, 1010), 40);
  EXPECT_EQ(path.frames, truth);
  EXPECT_GT(path.score, 0.8 * truth.size());  // every bump collected, less the small cost per beat
}

// The intervals shrink by 5 % a beat from 60 to 30 frames (a doubling of the tempo, an accelerando), then
// grow back: every impulse is a beat (to the states' lattice, a frame or two), although no fixed period fits.
TEST(TrackBeatsVaryingTempo, AnAccelerandoAndRitardandoOfAnOctaveIsFollowedBeatByBeat) {
  std::vector<int> truth = {5};
  double interval = 60;
  for (int k = 0; k < 14; ++k) truth.push_back(truth.back() + static_cast<int>(std::round(interval *= 0.95)));
  for (int k = 0; k < 14; ++k) truth.push_back(truth.back() + static_cast<int>(std::round(interval /= 0.95)));
  const auto path = track_beats_varying_tempo(impulses(truth, truth.back() + 5), 42);
  expect_on(path.frames, truth, 2);
}

// A jump of the interval by half (40 -> 60 frames) is beyond max_change (±22 %): the path cannot take it from
// one beat to the next, so it does not hit every impulse; allowed a larger change, it does.
TEST(TrackBeatsVaryingTempo, TheLargestChangePerBeatBoundsWhatIsFollowed) {
  std::vector<int> truth;
  for (int f = 5; f < 400; f += 40) truth.push_back(f);
  for (int f = truth.back() + 60; f < 1000; f += 60) truth.push_back(f);
  const auto curve = impulses(truth, 1000);
  const auto bounded = track_beats_varying_tempo(curve, 48).frames;
  int hits = 0;
  for (int b : bounded) hits += curve[b] > 0.5;
  EXPECT_LT(hits, static_cast<int>(truth.size()));
  VaryingTempoOptions loose;
  loose.max_change = 0.45;
  loose.change_weight = 1;
  expect_on(track_beats_varying_tempo(curve, 48, loose).frames, truth, 1);
}

TEST(TrackBeatsVaryingTempo, NoBeatsBeforeTheFirstOnset) {
  std::vector<int> truth;
  for (int f = 300; f < 1000; f += 35) truth.push_back(f);
  const auto path = track_beats_varying_tempo(impulses(truth, 1000), 35);
  ASSERT_FALSE(path.frames.empty());
  EXPECT_EQ(path.frames.front(), 300);
}

TEST(TrackBeatsVaryingTempo, EmptyCurveOrPeriodBelowAFrameGivesNoBeats) {
  EXPECT_TRUE(track_beats_varying_tempo({}, 40).frames.empty());
  EXPECT_TRUE(track_beats_varying_tempo(std::vector<double>(100, 1.0), 0.5).frames.empty());
}

}  // namespace
}  // namespace keypose
