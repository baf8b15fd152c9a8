// Properties every stage keeps whatever it is given: for finite input no NaN or Inf leaves it, and degenerate
// input (empty, one frame, one marker, a pose that never moves, silence, a blip of audio) gives either a
// clear error or a valid (possibly empty) result — never a crash or a non-finite number.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/body_model.h"
#include "core/body/prepare_body_motion.h"
#include "core/keypose/compute_energy.h"
#include "core/keypose/extract_keyposes.h"
#include "core/keypose/speed_keyposes.h"
#include "core/lowdim/compare_prototypes.h"
#include "core/lowdim/normalize_motion.h"
#include "core/rhythm/beats_from_motion.h"
#include "core/rhythm/track_beats.h"
#include "core/synth/synthesize_dance.h"

namespace keypose {
namespace {

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

bool all_finite(const MatrixRX& m) {
  return m.allFinite();
}

bool all_finite(const MatrixRXf& m) {
  return m.allFinite();
}

// A clear error has a message; a result is checked by the caller.
template <typename T>
void expect_clear_error_or(const Result<T>& r, const char* what) {
  if (!r) EXPECT_FALSE(r.error().message.empty()) << what << ": an error must say what is wrong";
}

BodyMotion motion_of(const MatrixRX& positions, double fps = 120) {
  BodyMotion m;
  m.positions = positions.cast<float>();
  m.fps = fps;
  m.found.setOnes(1, kBodyMarkerCount);
  m.synthesized.setZero(1, kBodyMarkerCount);
  return m;
}

// A random walk of every marker around the demo's first pose: finite, noisy, any direction.
BodyMotion random_motion(int frames, unsigned seed) {
  auto dance = synthesize_dance();
  EXPECT_TRUE(dance.ok());
  const MatrixRX start = dance->performers.front().positions.cast<double>();
  MatrixRX p(frames, 3 * kBodyMarkerCount);
  std::mt19937 random(seed);
  std::normal_distribution<double> step(0, 0.004);
  p.row(0) = start.row(0);
  for (int f = 1; f < frames; ++f)
    for (int c = 0; c < p.cols(); ++c) p(f, c) = p(f - 1, c) + step(random);
  return motion_of(p);
}

BeatGrid beats_every(double period, double until) {
  BeatGrid b;
  for (double t = period; t < until; t += period) b.times_s.push_back(t);
  b.confidence.assign(b.times_s.size(), 1.0);
  return b;
}

TEST(StageProperties, RandomFiniteMotionGivesFiniteEnergyKeyposesBeatsAndNormalisation) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const BodyMotion m = random_motion(600, seed);
    auto energy = compute_energy(m);
    ASSERT_TRUE(energy.ok()) << energy.error().message;
    EXPECT_TRUE(all_finite(energy->global));
    EXPECT_TRUE(all_finite(energy->local));
    auto keyposes = extract_keyposes(m, beats_every(0.5, 5));
    ASSERT_TRUE(keyposes.ok()) << keyposes.error().message;
    for (const Keypose& k : keyposes->keyposes) {
      EXPECT_GE(k.frame, 0);
      EXPECT_LT(k.frame, 600);
    }
    auto speed = speed_keyposes(m, beats_every(0.5, 5));
    ASSERT_TRUE(speed.ok()) << speed.error().message;
    for (const auto& part : speed->speeds) EXPECT_TRUE(all_finite(part));
    auto beats = beats_from_motion(*energy);
    expect_clear_error_or(beats, "beats_from_motion");
    if (beats) {
      EXPECT_TRUE(all_finite(beats->times_s));
      EXPECT_TRUE(std::isfinite(beats->tempo_bpm));
    }
    auto normalized = normalize_motion(m.positions.cast<double>());
    ASSERT_TRUE(normalized.ok()) << normalized.error().message;
    EXPECT_TRUE(all_finite(*normalized));
  }
}

TEST(StageProperties, EmptyAndOneFrameMotionGiveAClearErrorOrAFiniteResult) {
  for (int frames : {0, 1, 2}) {
    const BodyMotion m = motion_of(MatrixRX::Constant(frames, 3 * kBodyMarkerCount, 0.5));
    auto energy = compute_energy(m);
    expect_clear_error_or(energy, "compute_energy");
    if (energy) EXPECT_TRUE(all_finite(energy->global) && all_finite(energy->local));
    auto keyposes = extract_keyposes(m, beats_every(0.5, 2));
    expect_clear_error_or(keyposes, "extract_keyposes");
    auto speed = speed_keyposes(m, beats_every(0.5, 2));
    expect_clear_error_or(speed, "speed_keyposes");
    auto normalized = normalize_motion(m.positions.cast<double>());
    expect_clear_error_or(normalized, "normalize_motion");
    if (normalized) EXPECT_TRUE(all_finite(*normalized));
  }
}

TEST(StageProperties, APoseThatNeverMovesHasZeroEnergyAndNoNaN) {
  auto dance = synthesize_dance();
  ASSERT_TRUE(dance.ok());
  MatrixRX still = dance->performers.front().positions.row(0).cast<double>().replicate(480, 1);
  const BodyMotion m = motion_of(still);
  auto energy = compute_energy(m);
  ASSERT_TRUE(energy.ok());
  for (double e : energy->global) EXPECT_NEAR(e, 0, 1e-9);
  auto keyposes = extract_keyposes(m, beats_every(0.5, 4));
  ASSERT_TRUE(keyposes.ok()) << keyposes.error().message;
  auto beats = beats_from_motion(*energy);
  expect_clear_error_or(beats, "beats_from_motion on a still pose");
  if (beats) EXPECT_TRUE(all_finite(beats->times_s));
  LowDimTake take{"still", still, {0, 60, 120, 180, 240, 300, 360, 420}, CycleRange{0, 480}};
  auto lowdim = compare_prototypes({take});
  expect_clear_error_or(lowdim, "compare_prototypes on a still pose");
  if (lowdim) {
    EXPECT_TRUE(all_finite(lowdim->rho_keypose));
    EXPECT_TRUE(all_finite(lowdim->keypose_total_mm));
  }
}

TEST(StageProperties, OneMarkerAndNoMarkerTakesGiveAClearErrorOrFinitePositions) {
  for (int markers : {0, 1}) {
    Take take;
    take.fps = 100;
    take.positions = MatrixRXf::Constant(50, 3 * markers, 0.1f);
    take.valid.setOnes(50, markers);
    for (int i = 0; i < markers; ++i) take.labels.push_back("LFHD");
    auto motion = prepare_body_motion(take);
    expect_clear_error_or(motion, "prepare_body_motion");
    if (motion) EXPECT_TRUE(all_finite(motion->positions));
  }
}

TEST(StageProperties, NoTakesForTheLowDimensionalModelIsAClearError) {
  auto lowdim = compare_prototypes({});
  ASSERT_FALSE(lowdim.ok());
  EXPECT_FALSE(lowdim.error().message.empty());
}

TEST(StageProperties, SilenceEmptyAndVeryShortAudioGiveAClearErrorOrAFiniteGrid) {
  const std::vector<std::pair<int, double>> cases = {
      {0, 44100}, {100, 44100}, {4410, 44100}, {10 * 22050, 22050}};
  for (const auto& [n, rate] : cases) {
    AudioSignal audio;
    audio.samples.assign(n, 0.0f);
    audio.sample_rate = rate;
    auto beats = track_beats(audio);
    expect_clear_error_or(beats, "track_beats");
    if (beats) {
      EXPECT_TRUE(all_finite(beats->times_s));
      EXPECT_TRUE(all_finite(beats->confidence));
      EXPECT_TRUE(std::isfinite(beats->tempo_bpm));
    }
  }
  AudioSignal no_rate;
  no_rate.samples.assign(1000, 0.1f);
  EXPECT_FALSE(track_beats(no_rate).ok());
}

TEST(StageProperties, LoudNoiseAudioGivesFiniteBeats) {
  AudioSignal audio;
  audio.sample_rate = 22050;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> noise(-1, 1);
  for (int i = 0; i < 8 * 22050; ++i) audio.samples.push_back(noise(random));
  auto beats = track_beats(audio);
  expect_clear_error_or(beats, "track_beats on noise");
  if (beats) {
    EXPECT_TRUE(all_finite(beats->times_s));
    EXPECT_TRUE(std::isfinite(beats->tempo_bpm));
  }
}

}  // namespace
}  // namespace keypose
