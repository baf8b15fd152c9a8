#include "core/rhythm/track_beats.h"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "core/rhythm/beat_scores.h"
#include "core/rhythm/onset_strength.h"

namespace keypose {
namespace {

constexpr double kRate = 22050;

// A short noise burst (a click, or a hi-hat when high-passed) added at time t.
void add_click(AudioSignal& a, double t, float gain, bool high_pass, std::mt19937& rng) {
  std::normal_distribution<float> noise(0, 1);
  const size_t start = static_cast<size_t>(t * kRate);
  float previous = 0;
  for (size_t i = 0; i < static_cast<size_t>(0.04 * kRate) && start + i < a.samples.size(); ++i) {
    float v = noise(rng);
    const float hp = v - previous;  // first difference: mostly above 5 kHz... and the band up to it
    previous = v;
    if (high_pass) v = hp;
    a.samples[start + i] += gain * v * std::exp(-static_cast<float>(i) / (0.01f * kRate));
  }
}

// A kick drum: a 60 Hz tone with a 120 ms decay (nothing above the bass band).
void add_kick(AudioSignal& a, double t, float gain) {
  const size_t start = static_cast<size_t>(t * kRate);
  for (size_t i = 0; i < static_cast<size_t>(0.3 * kRate) && start + i < a.samples.size(); ++i) {
    const double s = i / kRate;
    const double attack = std::min(1.0, s / 0.003);
    a.samples[start + i] += gain * attack * std::exp(-s / 0.12) * std::sin(2 * M_PI * 60 * s);
  }
}

AudioSignal silence(double seconds) {
  AudioSignal a;
  a.sample_rate = kRate;
  a.samples.assign(static_cast<size_t>(seconds * kRate), 0.0f);
  return a;
}

// Beat times of a tempo that moves linearly from bpm0 to bpm1 over the given span (phase = integral of rate).
std::vector<double> drifting_beats(double start, double seconds, double bpm0, double bpm1) {
  std::vector<double> beats;
  double t = start;
  while (t < start + seconds) {
    beats.push_back(t);
    const double bpm = bpm0 + (bpm1 - bpm0) * (t - start) / seconds;
    t += 60.0 / bpm;
  }
  return beats;
}

BeatScores score(const std::vector<double>& truth, const BeatGrid& grid) {
  BeatScoreOptions o;
  o.min_beat_time_s = 0;
  return beat_scores(truth, grid.times_s, o);
}

// A tone of three harmonics with a 10 ms linear attack and a 200 ms decay (a plucked or struck note).
void add_tone(AudioSignal& a, double t, float gain) {
  const size_t start = static_cast<size_t>(t * kRate);
  for (size_t i = 0; i < static_cast<size_t>(0.4 * kRate) && start + i < a.samples.size(); ++i) {
    const double s = i / kRate;
    double v = 0;
    for (int k = 1; k <= 3; ++k) v += std::sin(2 * M_PI * 330 * k * s) / k;
    a.samples[start + i] += gain * std::min(1.0, s / 0.01) * std::exp(-s / 0.2) * v;
  }
}

// Mean signed error (beat − nearest true onset, seconds) over the beats within 70 ms of one.
double mean_signed_error(const std::vector<double>& truth, const std::vector<double>& beats) {
  double sum = 0;
  int matched = 0;
  for (double b : beats) {
    double nearest = 1e9;
    for (double t : truth) nearest = std::abs(b - t) < std::abs(nearest) ? b - t : nearest;
    if (std::abs(nearest) < 0.07) sum += nearest, ++matched;
  }
  return matched > 0 ? sum / matched : NAN;
}

// The onset curve peaks before the onsets (OnsetStrengthOptions::lead_s): with its lead the beats land on
// them, without it they are early. Measured: -1.2 to +4.3 ms with the lead, -11.2 to -5.7 ms without (a
// louder background and a slower attack make the peak later).
TEST(TrackBeats, OnsetsOfKnownTimeGetBeatsWithoutSystematicDelay) {
  const std::vector<double> truth = drifting_beats(0.5, 18.5, 120, 120);
  for (const float noise_gain : {0.003f, 0.03f}) {
    for (int kind = 0; kind < 3; ++kind) {
      std::mt19937 rng(20 + kind);
      std::normal_distribution<float> noise(0, noise_gain);
      AudioSignal a = silence(20);
      for (float& v : a.samples) v = noise(rng);  // a background, as music always has
      for (double t : truth) {
        if (kind == 0) add_click(a, t, 0.3f, false, rng);
        if (kind == 1) add_kick(a, t, 0.3f);
        if (kind == 2) add_tone(a, t, 0.3f);
      }
      const auto with_lead = track_beats(a);
      BeatTrackOptions no_lead;
      no_lead.onset.lead_s = 0;
      const auto without = track_beats(a, no_lead);
      ASSERT_TRUE(with_lead.ok() && without.ok());
      const double e = mean_signed_error(truth, with_lead->times_s),
                   e0 = mean_signed_error(truth, without->times_s);
      std::printf("kind %d, noise %.3f: mean error %+.1f ms (without the lead %+.1f ms)\n", kind, noise_gain,
                  1e3 * e, 1e3 * e0);
      EXPECT_LT(std::abs(e), 0.005) << kind << " " << noise_gain;
      EXPECT_LT(e0, -0.004) << kind << " " << noise_gain;
    }
  }
}

// The steady DP's last beat is the best end of a chain near the end of the signal, not the latest bump: a
// faint click 80 ms after the last beat of a train must not replace it.
TEST(TrackBeats, TheLastBeatIsTheLastOnsetNotAFaintBumpAfterIt) {
  std::mt19937 rng(3);
  AudioSignal a = silence(10.4);
  const std::vector<double> truth = drifting_beats(0.5, 9.75, 120, 120);  // 0.5 ... 10.0 s
  for (double t : truth) add_click(a, t, 0.5f, false, rng);
  add_click(a, truth.back() + 0.08, 0.05f, false, rng);
  const auto grid = track_beats(a);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  ASSERT_FALSE(grid->times_s.empty());
  EXPECT_NEAR(grid->times_s.back(), truth.back(), 0.02);
  EXPECT_GE(score(truth, *grid).f_measure, 0.99);
}

TEST(TrackBeats, ClickTrainAt120BpmGivesEveryBeatOnTime) {
  std::mt19937 rng(1);
  AudioSignal a = silence(20);
  const std::vector<double> truth = drifting_beats(0.3, 19.5, 120, 120);
  for (double t : truth) add_click(a, t, 0.5f, false, rng);
  const auto grid = track_beats(a);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  EXPECT_NEAR(grid->tempo_bpm, 120, 1.0);
  const BeatScores s = score(truth, *grid);
  EXPECT_GE(s.f_measure, 0.97);
  EXPECT_GE(s.cmlt, 0.95);
  ASSERT_EQ(grid->confidence.size(), grid->times_s.size());
  double error = 0;
  int matched = 0;
  for (double b : grid->times_s) {
    double nearest = 1e9;
    for (double t : truth) nearest = std::abs(b - t) < std::abs(nearest) ? b - t : nearest;
    if (std::abs(nearest) < 0.07) error += std::abs(nearest), ++matched;
  }
  EXPECT_LT(error / matched, 0.02);  // mean timing error under 20 ms
  for (size_t i = 2; i + 2 < grid->confidence.size(); ++i) {
    EXPECT_GT(grid->confidence[i], 0.6) << i;  // a clean click train is certain
    EXPECT_LE(grid->confidence[i], 1.0) << i;
  }
  EXPECT_EQ(grid->source, BeatSource::kMusic);
}

TEST(TrackBeats, FollowsATempoDriftFrom120To126BpmOverAMinute) {
  std::mt19937 rng(2);
  AudioSignal a = silence(61);
  const std::vector<double> truth = drifting_beats(0.5, 60, 120, 126);
  for (double t : truth) add_click(a, t, 0.5f, false, rng);
  const auto grid = track_beats(a);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  const BeatScores s = score(truth, *grid);
  EXPECT_GE(s.f_measure, 0.97);
  EXPECT_GE(s.cmlt, 0.95);
  // The last ten seconds are at 125-126 BPM: the grid's local intervals follow.
  const auto& b = grid->times_s;
  ASSERT_GT(b.size(), 20u);
  const double late_bpm = 60.0 * 10 / (b[b.size() - 1] - b[b.size() - 11]);
  EXPECT_NEAR(late_bpm, 125.5, 1.0);
  const double early_bpm = 60.0 * 10 / (b[10] - b[0]);
  EXPECT_NEAR(early_bpm, 120.5, 1.0);
}

TEST(TrackBeats, FollowsASlowingTempoFrom128To116BpmOverFortySeconds) {
  std::mt19937 rng(12);
  AudioSignal a = silence(41);
  const std::vector<double> truth = drifting_beats(0.5, 40, 128, 116);
  for (double t : truth) add_click(a, t, 0.5f, false, rng);
  const auto grid = track_beats(a);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  const BeatScores s = score(truth, *grid);
  EXPECT_GE(s.f_measure, 0.97);
  EXPECT_GE(s.cmlt, 0.95);
  const auto& b = grid->times_s;
  ASSERT_GT(b.size(), 20u);
  EXPECT_NEAR(60.0 * 10 / (b[10] - b[0]), 127, 1.5);
  EXPECT_NEAR(60.0 * 10 / (b[b.size() - 1] - b[b.size() - 11]), 117, 1.5);
}

// Syncopation: every second off-beat carries a loud accent (kick and snare-like noise together), so the
// strongest onsets of a bar are not on its beats; the steady quieter beats must still win.
TEST(TrackBeats, SyncopatedOffBeatAccentsDoNotTakeThePhase) {
  std::mt19937 rng(13);
  AudioSignal a = silence(24);
  const std::vector<double> truth = drifting_beats(0.3, 23, 110, 110);
  const double half = 30.0 / 110;
  for (size_t i = 0; i < truth.size(); ++i) {
    add_kick(a, truth[i], 0.5f);
    add_click(a, truth[i], 0.3f, false, rng);
    if (i % 2 == 1) {
      add_kick(a, truth[i] + half, 0.3f);
      add_click(a, truth[i] + half, 0.7f, false, rng);
    }
  }
  const auto grid = track_beats(a);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  EXPECT_NEAR(grid->tempo_bpm, 110, 1.5);
  const BeatScores s = score(truth, *grid);
  EXPECT_GE(s.f_measure, 0.95);
  EXPECT_GE(s.cmlt, 0.9);
}

TEST(TrackBeats, FromAKeptOnsetCurveGivesTheSameBeatsAsFromAudio) {
  std::mt19937 rng(14);
  AudioSignal a = silence(20);
  for (double t : drifting_beats(0.4, 19, 100, 100)) {
    add_kick(a, t, 0.6f);
    add_click(a, t + 0.3, 0.8f, true, rng);
  }
  const auto from_audio = track_beats(a);
  const auto onset = onset_strength(a);
  ASSERT_TRUE(from_audio.ok() && onset.ok());
  const auto from_curve = track_beats(*onset);
  ASSERT_TRUE(from_curve.ok());
  EXPECT_EQ(from_curve->times_s, from_audio->times_s);  // the bass check included (see the test below)
  EXPECT_EQ(from_curve->confidence, from_audio->confidence);
}

TEST(TrackBeats, LouderOffBeatHiHatsDoNotMoveThePhaseFromTheKick) {
  std::mt19937 rng(3);
  AudioSignal a = silence(20);
  const std::vector<double> truth = drifting_beats(0.4, 19, 100, 100);
  for (double t : truth) {
    add_kick(a, t, 0.6f);
    add_click(a, t + 0.3, 0.8f, true, rng);  // halfway to the next beat, and louder
  }
  const auto grid = track_beats(a);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  EXPECT_NEAR(grid->tempo_bpm, 100, 1.5);
  const BeatScores s = score(truth, *grid);
  EXPECT_GE(s.f_measure, 0.95);
  EXPECT_GE(s.cmlt, 0.9);

  // Without the bass check the hi-hats win: the test above would be vacuous if they did not.
  BeatTrackOptions no_check;
  no_check.offbeat_margin = 0;
  const auto offbeat = track_beats(a, no_check);
  ASSERT_TRUE(offbeat.ok());
  EXPECT_LT(score(truth, *offbeat).f_measure, 0.2);
}

TEST(TrackBeats, WaltzAccentsGiveTheBeatNotTheBar) {
  std::mt19937 rng(4);
  AudioSignal a = silence(24);
  const std::vector<double> truth = drifting_beats(0.2, 23.5, 90, 90);
  for (size_t i = 0; i < truth.size(); ++i) add_click(a, truth[i], i % 3 == 0 ? 0.8f : 0.3f, false, rng);
  const auto grid = track_beats(a);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  EXPECT_NEAR(grid->tempo_bpm, 90, 1.5);
  EXPECT_GE(score(truth, *grid).f_measure, 0.95);
}

TEST(TrackBeats, PulseTrainTrackerOfTheMethodFindsASteadyBeat) {
  std::mt19937 rng(5);
  AudioSignal a = silence(15);
  const std::vector<double> truth = drifting_beats(0.25, 14.5, 110, 110);
  for (double t : truth) add_click(a, t, 0.5f, false, rng);
  BeatTrackOptions o;
  o.tracker = BeatTracker::kPulseTrain;
  const auto grid = track_beats(a, o);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  EXPECT_NEAR(grid->tempo_bpm, 110, 1.5);
  EXPECT_GE(score(truth, *grid).f_measure, 0.95);
}

// Beat times of a rubato: the tempo swings as bpm(t) = centre + swing · sin(2π t / cycle) (phrases that push
// and hold back), the phase the integral of the rate.
std::vector<double> rubato_beats(double start, double seconds, double centre, double swing, double cycle) {
  std::vector<double> beats;
  for (double t = start; t < start + seconds;) {
    beats.push_back(t);
    t += 60.0 / (centre + swing * std::sin(2 * M_PI * (t - start) / cycle));
  }
  return beats;
}

// 110 BPM ± 30 in 12-s phrases (80 to 140 BPM: no fixed period fits), clicks on every beat. The varying-tempo
// DP follows it beat by beat; the steady DP cannot (the contrast that shows the test is not vacuous).
// (Whether the automatic choice takes it depends on how far the 6-s windows' tempi stray: the real Chopin
// piano in tests/accuracy checks the choice.)
TEST(TrackBeats, RubatoFromEightyTo140BpmIsFollowedByTheVaryingTempoTracker) {
  std::mt19937 rng(15);
  AudioSignal a = silence(37);
  const std::vector<double> truth = rubato_beats(0.5, 36, 110, 30, 12);
  for (double t : truth) add_click(a, t, 0.5f, false, rng);
  const auto onset = onset_strength(a);
  ASSERT_TRUE(onset.ok());
  BeatTrackOptions varying;
  varying.tracker = BeatTracker::kVaryingTempo;
  const auto grid = track_beats(*onset, varying);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  const BeatScores s = score(truth, *grid);
  EXPECT_GE(s.f_measure, 0.95);
  EXPECT_GE(s.cmlt, 0.9);
  // Confidence judges each interval against the local one, not the song's period: the clean clicks stay sure.
  double sure = 0;
  for (size_t i = 2; i + 2 < grid->confidence.size(); ++i) sure += grid->confidence[i] > 0.6;
  EXPECT_GE(sure / (grid->confidence.size() - 4), 0.9);
  BeatTrackOptions steady;
  steady.tracker = BeatTracker::kDynamicProgramming;
  const auto fixed = track_beats(*onset, steady);
  ASSERT_TRUE(fixed.ok());
  EXPECT_LT(score(truth, *fixed).f_measure, s.f_measure - 0.1);
}

// On a steady click train the automatic choice keeps the steady DP: the same beats as asking for it.
TEST(TrackBeats, SteadyMusicKeepsTheSteadyTrackerUnderTheAutomaticChoice) {
  std::mt19937 rng(16);
  AudioSignal a = silence(30);
  const std::vector<double> truth = drifting_beats(0.4, 29, 96, 98);
  for (size_t i = 0; i < truth.size(); ++i) add_click(a, truth[i], i % 4 == 0 ? 0.7f : 0.4f, false, rng);
  BeatTrackOptions steady;
  steady.tracker = BeatTracker::kDynamicProgramming;
  const auto automatic = track_beats(a), fixed = track_beats(a, steady);
  ASSERT_TRUE(automatic.ok() && fixed.ok());
  EXPECT_EQ(automatic->times_s, fixed->times_s);
  EXPECT_GE(score(truth, *automatic).f_measure, 0.97);
}

// 7/8 as 2 + 2 + 3 eighths (0.25 s each, a bar of 1.75 s), loud on the bar, medium on each group, soft
// elsewhere: the eighth pulse (240 BPM) is above the range, the uneven groups are no isochronous beat, so the
// beat is every second eighth at 120 BPM. Every tracked beat must land on a click (the accents must not pull
// it between them), with the tempo at 120 and the beats crossing the odd bar lines without a break.
TEST(TrackBeats, SevenEightPatternKeepsTheBeatsOnThePulse) {
  std::mt19937 rng(17);
  AudioSignal a = silence(29);
  std::vector<double> eighths;
  for (int k = 0; 0.3 + 0.25 * k < 28.5; ++k) {
    const int in_bar = k % 7;
    const float gain = in_bar == 0 ? 0.8f : (in_bar == 2 || in_bar == 4) ? 0.5f : 0.25f;
    eighths.push_back(0.3 + 0.25 * k);
    add_click(a, eighths.back(), gain, false, rng);
  }
  for (BeatTracker tracker : {BeatTracker::kAutomatic, BeatTracker::kVaryingTempo}) {
    BeatTrackOptions o;
    o.tracker = tracker;
    const auto grid = track_beats(a, o);
    ASSERT_TRUE(grid.ok()) << grid.error().message;
    EXPECT_NEAR(grid->tempo_bpm, 120, 2) << static_cast<int>(tracker);
    const BeatScores s = score(eighths, *grid);
    EXPECT_GE(s.precision, 0.97) << static_cast<int>(tracker);  // on the clicks
    EXPECT_GE(s.recall, 0.47) << static_cast<int>(tracker);     // every second one, all along
  }
}

TEST(TrackBeats, SilenceIsAClearErrorNotNaN) {
  const auto grid = track_beats(silence(10));
  ASSERT_FALSE(grid.ok());
  EXPECT_EQ(grid.error().code, ErrorCode::kNotEnoughData);
  EXPECT_NE(grid.error().message.find("silent"), std::string::npos) << grid.error().message;
}

TEST(TrackBeats, LeadingAndTrailingSilenceGetNoBeats) {
  std::mt19937 rng(6);
  AudioSignal a = silence(30);
  const std::vector<double> truth = drifting_beats(8, 14, 120, 120);
  for (double t : truth) add_click(a, t, 0.5f, false, rng);
  const auto grid = track_beats(a);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  ASSERT_FALSE(grid->times_s.empty());
  EXPECT_GT(grid->times_s.front(), 7.5);
  EXPECT_LT(grid->times_s.back(), 22.5);
}

TEST(TrackBeats, VeryShortAudioIsNotEnoughData) {
  std::mt19937 rng(7);
  AudioSignal a = silence(1.0);
  add_click(a, 0.2, 0.5f, false, rng);
  add_click(a, 0.7, 0.5f, false, rng);
  const auto grid = track_beats(a);
  ASSERT_FALSE(grid.ok());
  EXPECT_EQ(grid.error().code, ErrorCode::kNotEnoughData);
  AudioSignal tiny = silence(0.001);
  EXPECT_FALSE(track_beats(tiny).ok());
  EXPECT_EQ(track_beats(AudioSignal{}).error().code, ErrorCode::kEmptyInput);
}

TEST(TrackBeatsInCurve, WorksOnAnyStrengthCurveSuchAsMotionEnergy) {
  // A 25 fps curve with smooth bumps every 0.6 s (100 BPM), as a dancer's energy might give.
  const double fps = 25;
  std::vector<double> curve(static_cast<size_t>(40 * fps));
  for (size_t i = 0; i < curve.size(); ++i) {
    const double phase = std::fmod(i / fps - 0.1, 0.6) / 0.6;
    curve[i] =
        std::exp(-0.5 * std::pow((phase - 0.0) / 0.08, 2)) + std::exp(-0.5 * std::pow((phase - 1) / 0.08, 2));
  }
  BeatTrackOptions o;
  o.source = BeatSource::kMotion;
  const auto grid = track_beats_in_curve(curve, fps, o);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  EXPECT_EQ(grid->source, BeatSource::kMotion);
  EXPECT_NEAR(grid->tempo_bpm, 100, 2);
  const std::vector<double> truth = drifting_beats(0.1, 39.8, 100, 100);
  EXPECT_GE(score(truth, *grid).f_measure, 0.95);
}

TEST(TrackBeatsInCurve, RejectsBadInput) {
  const std::vector<double> curve(1000, 1.0);
  EXPECT_EQ(track_beats_in_curve(curve, 0).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(track_beats_in_curve({}, 100).error().code, ErrorCode::kEmptyInput);
  EXPECT_EQ(track_beats_in_curve(curve, 100).error().code, ErrorCode::kNotEnoughData);  // constant
  std::vector<double> bad = curve;
  bad[10] = NAN;
  EXPECT_EQ(track_beats_in_curve(bad, 100).error().code, ErrorCode::kInvalidArgument);
  BeatTrackOptions o;
  o.refine_share = 0.7;
  EXPECT_EQ(track_beats_in_curve(curve, 100, o).error().code, ErrorCode::kInvalidArgument);
  BeatTrackOptions v;
  v.varying.steps_per_octave = 0;
  EXPECT_EQ(track_beats_in_curve(curve, 100, v).error().code, ErrorCode::kInvalidArgument);
  BeatTrackOptions st;
  st.steadiness.min_share = 1.5;
  EXPECT_EQ(track_beats_in_curve(curve, 100, st).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
