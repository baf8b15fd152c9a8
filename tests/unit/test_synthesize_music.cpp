#include "core/synth/synthesize_music.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace keypose {
namespace {

// 40 beats from 100 to 104 BPM, starting at 0.5 s.
BeatGrid drifting_beats() {
  BeatGrid g;
  g.source = BeatSource::kSynth;
  double t = 0.5;
  for (int i = 0; i < 40; ++i) {
    g.times_s.push_back(t);
    g.confidence.push_back(1);
    t += 60.0 / (100 + 4.0 * i / 38);
  }
  return g;
}

// RMS of the samples in [t0, t1).
double rms(const AudioSignal& a, double t0, double t1) {
  const long s0 = std::max(0L, std::lround(t0 * a.sample_rate));
  const long s1 = std::min<long>(a.samples.size(), std::lround(t1 * a.sample_rate));
  double sum = 0;
  for (long i = s0; i < s1; ++i) sum += static_cast<double>(a.samples[i]) * a.samples[i];
  return s1 > s0 ? std::sqrt(sum / (s1 - s0)) : 0.0;
}

TEST(SynthesizeMusic, SamplesAreFiniteUnclippedAndLastASecondPastTheLastBeat) {
  const BeatGrid beats = drifting_beats();
  const AudioSignal a = synthesize_music(beats).value();
  EXPECT_EQ(a.sample_rate, 44100);
  EXPECT_NEAR(a.duration_s(), beats.times_s.back() + 1.0, 1.0 / 44100);
  float peak = 0;
  for (float s : a.samples) {
    ASSERT_TRUE(std::isfinite(s));
    peak = std::max(peak, std::abs(s));
  }
  EXPECT_LE(peak, 1.0f);
  EXPECT_GT(peak, 0.3f);  // a real signal, not near silence
}

TEST(SynthesizeMusic, EnergyRisesAtEveryBeatWithin10Ms) {
  const BeatGrid beats = drifting_beats();
  const AudioSignal a = synthesize_music(beats).value();
  const auto& t = beats.times_s;
  for (size_t b = 0; b < t.size(); ++b) {
    // An onset: the 15 ms after the beat are much louder than the 20 ms shortly before it.
    EXPECT_GT(rms(a, t[b], t[b] + 0.015), 3 * rms(a, t[b] - 0.025, t[b] - 0.005)) << "beat " << b;
    // The loudest 10 ms window within a quarter beat either side starts within 10 ms of the beat.
    const double ibi = b + 1 < t.size() ? t[b + 1] - t[b] : t[b] - t[b - 1];
    double best_t = 0, best = -1;
    for (double w = t[b] - ibi / 4; w <= t[b] + ibi / 4; w += 0.001) {
      const double r = rms(a, w, w + 0.010);
      if (r > best) best = r, best_t = w;
    }
    EXPECT_LE(std::abs(best_t - t[b]), 0.010) << "beat " << b;
  }
}

TEST(SynthesizeMusic, BeatsAreLouderThanTheOffbeatEighths) {
  const BeatGrid beats = drifting_beats();
  const AudioSignal a = synthesize_music(beats).value();
  const auto& t = beats.times_s;
  double on = 0, off = 0;
  for (size_t b = 0; b + 1 < t.size(); ++b) {
    on += rms(a, t[b], t[b] + 0.05);
    off += rms(a, (t[b] + t[b + 1]) / 2, (t[b] + t[b + 1]) / 2 + 0.05);
  }
  EXPECT_GT(on, 2 * off);
  EXPECT_GT(off, 0.0);  // hats and melody are there between the beats
}

TEST(SynthesizeMusic, TheSameSeedGivesTheSameMusicAndAnotherAnotherMelody) {
  const BeatGrid beats = drifting_beats();
  MusicOptions o;
  const AudioSignal a = synthesize_music(beats, o).value();
  const AudioSignal b = synthesize_music(beats, o).value();
  EXPECT_EQ(a.samples, b.samples);
  o.seed = 99;
  const AudioSignal c = synthesize_music(beats, o).value();
  EXPECT_NE(a.samples, c.samples);
  o.sample_rate = 22050;
  const AudioSignal d = synthesize_music(beats, o).value();
  EXPECT_EQ(d.sample_rate, 22050);
  EXPECT_NEAR(d.duration_s(), a.duration_s(), 1.0 / 22050);
}

TEST(SynthesizeMusic, BadBeatGridsAreErrors) {
  BeatGrid one;
  one.times_s = {1.0};
  EXPECT_EQ(synthesize_music(one).error().code, ErrorCode::kNotEnoughData);
  BeatGrid backwards;
  backwards.times_s = {1.0, 2.0, 1.5};
  const auto r = synthesize_music(backwards);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find("beat 2"), std::string::npos);
  MusicOptions o;
  o.sample_rate = 100;
  EXPECT_EQ(synthesize_music(drifting_beats(), o).error().code, ErrorCode::kInvalidArgument);
  BeatGrid long_grid;
  long_grid.times_s = {0.0, 5000.0};
  EXPECT_EQ(synthesize_music(long_grid).error().code, ErrorCode::kTooLarge);
}

}  // namespace
}  // namespace keypose
