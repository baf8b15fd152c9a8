#include "core/keypose/extract_keyposes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <set>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "core/body/body_model.h"
#include "core/keypose/segment_error_table.h"

namespace keypose {
namespace {

constexpr double kFps = 120;
constexpr double kPeriod = 0.6;  // s between beats

// 0 → 1 with zero velocity at both ends.
double ease(double u) {
  return u * u * (3 - 2 * u);
}

// Progress that stops on every beat (t = k·kPeriod) and moves fastest between beats.
double stepwise(double t) {
  const double k = std::floor(t / kPeriod);
  return k + ease(t / kPeriod - k);
}

BeatGrid beats_every_period(int count) {
  BeatGrid g;
  for (int k = 1; k <= count; ++k) g.times_s.push_back(k * kPeriod);
  g.confidence.assign(g.times_s.size(), 1.0);
  g.source = BeatSource::kUser;
  return g;
}

bool is_hand(int m) {
  const std::string& n = body_model().markers[static_cast<size_t>(m)].name;
  return n == "LWRA" || n == "LWRB" || n == "LFIN" || n == "RWRA" || n == "RWRB" || n == "RFIN" ||
         n == "LELB" || n == "RELB";
}

// The body travels along X in steps that stop on every beat; optionally it also turns at a constant rate
// about its waist while the arms rise and fall in steps (stopping on every beat).
// After freeze_s the body holds still to the end.
BodyMotion dance(double seconds, bool spin, double freeze_s = 1e9) {
  BodyMotion motion;
  motion.fps = kFps;
  const int frames = static_cast<int>(seconds * kFps);
  motion.positions.resize(frames, 3 * kBodyMarkerCount);
  const Eigen::Vector3d c = body_model().rest_center();
  for (int f = 0; f < frames; ++f) {
    const double t = std::min(f / kFps, freeze_s), s = stepwise(t);
    const double arms = std::fmod(std::floor(s), 2.0) == 0 ? s - std::floor(s) : 1 - (s - std::floor(s));
    for (int m = 0; m < kBodyMarkerCount; ++m) {
      Eigen::Vector3d p = body_model().markers[static_cast<size_t>(m)].rest;
      if (spin) {
        if (is_hand(m)) p.z() += 0.3 * arms;
        p = c + Eigen::AngleAxisd(3.0 * t, Eigen::Vector3d::UnitZ()) * (p - c);
      } else {
        p.x() += 0.4 * s;
      }
      motion.positions.block<1, 3>(f, 3 * m) = p.transpose().cast<float>();
    }
  }
  return motion;
}

TEST(SelectKeyposes, GlobalCandidatesHavePriorityOverLocal) {
  const std::vector<Candidate> global{{100, 0}, {300, 2}};
  const std::vector<Candidate> local{{102, 0}, {200, 1}, {300, 3}, {400, 4}};
  const auto k = select_keyposes(global, local, 100);
  ASSERT_EQ(k.size(), 4u);
  EXPECT_EQ(k[0].frame, 100);  // beat 0: the global one, not the local 102
  EXPECT_EQ(k[0].source, KeyposeSource::kGlobal);
  EXPECT_EQ(k[1].frame, 200);  // beat 1: only a local candidate
  EXPECT_EQ(k[1].source, KeyposeSource::kLocal);
  EXPECT_EQ(k[2].beat, 2);
  EXPECT_EQ(k[2].source, KeyposeSource::kGlobal);
  // Beat 3's local candidate is frame 300, already beat 2's keypose: not extracted twice.
  EXPECT_EQ(k[3].beat, 4);
  EXPECT_EQ(k[3].frame, 400);
  EXPECT_DOUBLE_EQ(k[3].time_s, 4.0);
  EXPECT_STREQ(keypose_source_name(k[3].source), "local");
}

TEST(ExtractKeyposes, StepsThatStopOnTheBeatAreGlobalKeyposes) {
  const BeatGrid beats = beats_every_period(9);
  auto k = extract_keyposes(dance(6.3, false), beats);
  ASSERT_TRUE(k.ok()) << k.error().message;
  ASSERT_EQ(k->keyposes.size(), 9u);
  for (size_t j = 0; j < 9; ++j) {
    EXPECT_EQ(k->keyposes[j].beat, static_cast<int>(j));
    EXPECT_NEAR(k->keyposes[j].time_s, beats.times_s[j], 1.5 / kFps);
    EXPECT_EQ(k->keyposes[j].source, KeyposeSource::kGlobal);
  }
  // A pure translation: nothing moves in the body frame beyond the float rounding of the positions (a few
  // metres from the origin a coordinate rounds by ~1e-7 m, ~1e-5 m/s per marker at 120 fps), below what the
  // candidates treat as motionless: the local curve is one long hold, scaled by that floor, not by its noise.
  const CandidateOptions local = KeyposeOptions{}.local;
  EXPECT_LT(*std::max_element(k->energy.local.begin(), k->energy.local.end()), local.still_below);
  EXPECT_EQ(k->local_unit, local.still_below / local.scale_level);
  EXPECT_EQ(k->energy.global.size(), k->energy.local.size());
}

TEST(ExtractKeyposes, ArmsStoppingWhileTheBodyTurnsAreLocalKeyposes) {
  const BeatGrid beats = beats_every_period(9);
  auto k = extract_keyposes(dance(6.3, true), beats);
  ASSERT_TRUE(k.ok()) << k.error().message;
  // The steady turn keeps the global energy high at every beat; in the body frame only the arms move.
  EXPECT_TRUE(k->global_candidates.empty());
  ASSERT_EQ(k->keyposes.size(), 9u);
  for (size_t j = 0; j < 9; ++j) {
    EXPECT_EQ(k->keyposes[j].source, KeyposeSource::kLocal);
    EXPECT_NEAR(k->keyposes[j].time_s, beats.times_s[j], 1.5 / kFps);
  }
}

TEST(ExtractKeyposes, StillPosesToTheEndOfTheTakeAreNoKeyposes) {
  // The steps stop for good at 3.0 s (beat 5): the keyposes at beats 5..9 are one held pose the take ends in.
  const BeatGrid beats = beats_every_period(9);
  auto k = extract_keyposes(dance(6.3, false, 3.0), beats);
  ASSERT_TRUE(k.ok()) << k.error().message;
  ASSERT_EQ(k->keyposes.size(), 4u);
  EXPECT_EQ(k->keyposes.back().beat, 3);
  KeyposeOptions keep_all;
  keep_all.still_m = 0;
  auto all = extract_keyposes(dance(6.3, false, 3.0), beats, keep_all);
  ASSERT_TRUE(all.ok());
  EXPECT_GT(all->keyposes.size(), 6u);  // without the rule the hold is a keypose on (almost) every beat
}

TEST(ExtractKeyposes, OptimalMethodReplacesTheKeyposesAndKeepsTheEnergy) {
  const BeatGrid beats = beats_every_period(9);
  KeyposeOptions o;
  o.method = KeyposeMethod::kOptimal;
  auto k = extract_keyposes(dance(6.3, false), beats, o);
  ASSERT_TRUE(k.ok()) << k.error().message;
  EXPECT_EQ(k->method, KeyposeMethod::kOptimal);
  EXPECT_EQ(k->energy_keypose_count, 9);
  ASSERT_EQ(k->keyposes.size(), 9u);  // as many as the energy method found
  for (size_t j = 0; j < 9; ++j) {
    EXPECT_EQ(k->keyposes[j].source, KeyposeSource::kOptimal);
    EXPECT_EQ(k->keyposes[j].beat, static_cast<int>(j));
    // Near its beat (within Diff_Dt), but not on the stop: the steps go one way, so a stop is no corner and
    // the rebuild gains from poses either side of it.
    EXPECT_NEAR(k->keyposes[j].time_s, beats.times_s[j], 25.0 / 120 + 0.5 / kFps);
  }
  // The energy keyposes are among its choices, so it rebuilds at least as well (RMS over frames, markers).
  auto energy = extract_keyposes(dance(6.3, false), beats);
  ASSERT_TRUE(energy.ok());
  const SegmentErrorTable table(dance(6.3, false).positions);
  double squared = 0;
  int before = 0;
  for (const Keypose& e : energy->keyposes) {
    squared += table.squared_error(before, e.frame);
    before = e.frame;
  }
  squared += table.squared_error(before, table.frames() - 1);
  const double energy_rms_mm = 1000 * std::sqrt(squared / (table.frames() * 33.0));
  std::printf("stepping dance: optimal %.2f mm RMS, energy keyposes %.2f mm\n", k->optimal_rms_mm,
              energy_rms_mm);
  EXPECT_LE(k->optimal_rms_mm, energy_rms_mm + 1e-9);
  EXPECT_FALSE(k->global_candidates.empty());  // the energy and its candidates stay for the timeline
  EXPECT_EQ(k->energy.global.size(), 756u);
  o.optimal.count = 3;
  auto three = extract_keyposes(dance(6.3, false), beats, o);
  ASSERT_TRUE(three.ok());
  EXPECT_EQ(three->keyposes.size(), 3u);
  EXPECT_GT(three->optimal_rms_mm, k->optimal_rms_mm);
}

TEST(ExtractKeyposes, NoBeatsNoKeyposesAndErrorsPassOn) {
  auto k = extract_keyposes(dance(2, false), BeatGrid{});
  ASSERT_TRUE(k.ok());
  EXPECT_TRUE(k->keyposes.empty());
  EXPECT_EQ(k->energy.global.size(), 240u);
  BodyMotion bad;
  bad.fps = 120;
  bad.positions = MatrixRXf::Zero(10, 6);
  EXPECT_EQ(extract_keyposes(bad, beats_every_period(2)).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
