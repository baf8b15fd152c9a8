#include "core/keypose/optimal_keyposes.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/keypose/interpolation_error.h"
#include "core/keypose/segment_error_table.h"

namespace keypose {
namespace {

constexpr double kFps = 100;

BeatGrid beats_every(double period_s, int count, double first_s = 0) {
  BeatGrid g;
  for (int k = 0; k < count; ++k) g.times_s.push_back(first_s + k * period_s);
  g.confidence.assign(g.times_s.size(), 1.0);
  g.source = BeatSource::kUser;
  return g;
}

// Two markers moving piecewise-linearly through `corners` (frame, x of marker 1); marker 2 mirrors it in y.
BodyMotion piecewise_linear(int frames, const std::vector<std::pair<int, double>>& corners) {
  BodyMotion m;
  m.fps = kFps;
  MatrixRX p = MatrixRX::Zero(frames, 6);
  for (int t = 0; t < frames; ++t) {
    size_t k = 0;
    while (k + 2 < corners.size() && corners[k + 1].first <= t) ++k;
    const auto [a, xa] = corners[k];
    const auto [b, xb] = corners[k + 1];
    const double x = xa + (xb - xa) * (t - a) / static_cast<double>(b - a);
    p.row(t) << x, 0, 1, 0, -0.5 * x, 1;
  }
  m.positions = p.cast<float>();
  return m;
}

TEST(OptimalKeyposes, CornersOnTheBeatsAreChosenExactly) {
  // Beats every 0.5 s (50 frames); the motion turns at beats 2, 5 and 7 and nowhere else.
  const BodyMotion m = piecewise_linear(451, {{0, 0}, {100, 0.8}, {250, -0.2}, {350, 0.5}, {450, 0.1}});
  OptimalKeyposeOptions o;
  o.count = 3;
  auto k = optimal_keyposes(m, beats_every(0.5, 10), o);
  ASSERT_TRUE(k.ok()) << k.error().message;
  EXPECT_EQ(k->frames, (std::vector<int>{100, 250, 350}));
  EXPECT_EQ(k->beats, (std::vector<int>{2, 5, 7}));
  EXPECT_NEAR(k->rms_mm, 0, 1e-4);  // prefix-sum rounding
}

TEST(OptimalKeyposes, CornersBetweenTheDpFramesAreFoundByTheRefinement) {
  // The corners are 13 and 9 frames off their beats: inside Diff_Dt (±20 frames at 100 fps) but not on one of
  // the 5 evenly spread DP frames of the window (every 10 frames).
  const BodyMotion m = piecewise_linear(401, {{0, 0}, {113, 0.6}, {241, -0.4}, {400, 0.2}});
  OptimalKeyposeOptions o;
  o.count = 2;
  o.distance_s = 0.2;
  auto k = optimal_keyposes(m, beats_every(0.5, 8), o);
  ASSERT_TRUE(k.ok()) << k.error().message;
  EXPECT_EQ(k->frames, (std::vector<int>{113, 241}));
  EXPECT_NEAR(k->rms_mm, 0, 1e-4);  // prefix-sum rounding
}

TEST(OptimalKeyposes, KeyposesStayNearTheBeatsEvenWhenTheCornerIsNot) {
  // The only corner is at frame 75, midway between beats 1 and 2: the keypose must still be on a beat window.
  const BodyMotion m = piecewise_linear(301, {{0, 0}, {75, 1.0}, {300, 0}});
  OptimalKeyposeOptions o;
  o.count = 1;
  auto k = optimal_keyposes(m, beats_every(0.5, 7), o);
  ASSERT_TRUE(k.ok());
  ASSERT_EQ(k->frames.size(), 1u);
  const int beat_frame = 50 * k->beats[0];
  EXPECT_LE(std::abs(k->frames[0] - beat_frame), static_cast<int>(std::lround(25.0 / 120 * kFps)));
  EXPECT_GT(k->rms_mm, 1);  // the corner cannot be rebuilt exactly
}

// With every frame of every window in the DP, the selection is the exhaustive optimum.
TEST(OptimalKeyposes, MatchesExhaustiveSearchOverEveryPairOfBeatFrames) {
  std::srand(11);
  BodyMotion m;
  m.fps = kFps;
  MatrixRX p = MatrixRX::Random(240, 9);
  for (int t = 1; t < 240; ++t) p.row(t) = 0.9 * p.row(t - 1) + 0.1 * p.row(t);
  m.positions = p.cast<float>();
  const BeatGrid beats = beats_every(0.4, 6, 0.2);  // frames 20, 60, ..., 220
  OptimalKeyposeOptions o;
  o.count = 2;
  o.distance_s = 0.08;  // ±8 frames
  o.frames_per_beat = 17;
  auto k = optimal_keyposes(m, beats, o);
  ASSERT_TRUE(k.ok()) << k.error().message;

  const SegmentErrorTable table(m.positions);
  double best = std::numeric_limits<double>::infinity();
  for (int a = 1; a < 239; ++a)
    for (int b = a + 1; b < 239; ++b) {
      const int ba = static_cast<int>(std::lround((a - 20) / 40.0)),
                bb = static_cast<int>(std::lround((b - 20) / 40.0));
      if (std::abs(a - 20 - 40 * ba) > 8 || std::abs(b - 20 - 40 * bb) > 8 || ba == bb) continue;
      best =
          std::min(best, table.squared_error(0, a) + table.squared_error(a, b) + table.squared_error(b, 239));
    }
  const double rms_best = 1000 * std::sqrt(best / (240.0 * 3));
  EXPECT_NEAR(k->rms_mm, rms_best, 1e-9 * rms_best);
}

TEST(OptimalKeyposes, BudgetGivesTheFewestKeyposesThatMeetIt) {
  const BodyMotion m = piecewise_linear(451, {{0, 0}, {100, 0.8}, {250, -0.2}, {350, 0.5}, {450, 0.1}});
  OptimalKeyposeOptions o;
  o.budget_mm = 0.01;  // only the three corners rebuild it (almost) exactly
  auto k = optimal_keyposes(m, beats_every(0.5, 10), o);
  ASSERT_TRUE(k.ok()) << k.error().message;
  EXPECT_EQ(k->frames, (std::vector<int>{100, 250, 350}));
  o.budget_mm = 1e9;  // anything goes: one keypose
  k = optimal_keyposes(m, beats_every(0.5, 10), o);
  ASSERT_TRUE(k.ok());
  EXPECT_EQ(k->frames.size(), 1u);
}

TEST(OptimalKeyposes, RmsAgreesWithTheRebuildThroughTheChosenFrames) {
  std::srand(2);
  BodyMotion m;
  m.fps = kFps;
  m.positions = (MatrixRX::Random(300, 6) * 0.1).cast<float>();
  OptimalKeyposeOptions o;
  o.count = 4;
  auto k = optimal_keyposes(m, beats_every(0.5, 6, 0.25), o);
  ASSERT_TRUE(k.ok());
  std::vector<int> anchors{0};
  anchors.insert(anchors.end(), k->frames.begin(), k->frames.end());
  anchors.push_back(299);
  double squared = 0;
  for (size_t s = 0; s + 1 < anchors.size(); ++s)
    for (int t = anchors[s]; t < anchors[s + 1]; ++t) {
      const double u = static_cast<double>(t - anchors[s]) / (anchors[s + 1] - anchors[s]);
      squared += (m.positions.row(t).cast<double>() - ((1 - u) * m.positions.row(anchors[s]).cast<double>() +
                                                       u * m.positions.row(anchors[s + 1]).cast<double>()))
                     .squaredNorm();
    }
  EXPECT_NEAR(k->rms_mm, 1000 * std::sqrt(squared / (300 * 2)), 1e-6);
}

TEST(OptimalKeyposes, RejectsWhatItCannotDo) {
  const BodyMotion m = piecewise_linear(301, {{0, 0}, {100, 1}, {300, 0}});
  OptimalKeyposeOptions o;
  EXPECT_EQ(optimal_keyposes(m, beats_every(0.5, 6), o).error().code,
            ErrorCode::kInvalidArgument);  // no K, no budget
  o.count = 7;
  auto too_many = optimal_keyposes(m, beats_every(0.5, 6), o);
  ASSERT_FALSE(too_many.ok());
  EXPECT_EQ(too_many.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(too_many.error().message.find("beats lie inside the take"), std::string::npos);
  o.count = 0;
  o.budget_mm = 1e-9;  // the corner at 100 is on beat 2, but a budget of nothing with noise is unreachable
  BodyMotion noisy = m;
  std::srand(4);
  noisy.positions += (MatrixRX::Random(301, 6) * 0.01).cast<float>();
  auto unreachable = optimal_keyposes(noisy, beats_every(0.5, 6), o);
  ASSERT_FALSE(unreachable.ok());
  EXPECT_EQ(unreachable.error().code, ErrorCode::kNotEnoughData);
  EXPECT_NE(unreachable.error().message.find("best"), std::string::npos);
  o.budget_mm = 0;
  o.count = 1;
  EXPECT_EQ(optimal_keyposes(m, BeatGrid{}, o).error().code, ErrorCode::kNotEnoughData);
  BodyMotion short_take = m;
  short_take.positions.conservativeResize(2, 6);
  EXPECT_EQ(optimal_keyposes(short_take, beats_every(0.01, 2), o).error().code, ErrorCode::kNotEnoughData);
}

// What the app needs: a 3-minute 120 fps take of 33 markers with a beat every 0.5 s, as many keyposes as the
// energy method finds on such takes (one every second beat), few, and an error budget. Timed in CPU seconds
// (the machine is shared, so wall time says little); the bound is loose.
TEST(OptimalKeyposes, ThreeMinutesAt120FpsInUnderASecondOfCpu) {
  std::srand(9);
  BodyMotion m;
  m.fps = 120;
  const int frames = 3 * 60 * 120;
  MatrixRX p = MatrixRX::Random(frames, 99);
  for (int t = 1; t < frames; ++t) p.row(t) = 0.97 * p.row(t - 1) + 0.03 * p.row(t);
  m.positions = p.cast<float>();
  const BeatGrid beats = beats_every(0.5, 360, 0.25);
  auto timed = [&](const OptimalKeyposeOptions& o, const char* what) {
    const std::clock_t start = std::clock();
    auto k = optimal_keyposes(m, beats, o);
    const double s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    EXPECT_TRUE(k.ok()) << k.error().message;
    if (k.ok())
      std::printf("3 min at 120 fps, %s: %zu keyposes, %.1f mm, %.3f CPU s\n", what, k->frames.size(),
                  k->rms_mm, s);
    EXPECT_LT(s, 1.0) << what;
    return k;
  };
  for (int count : {180, 20, 1}) {
    OptimalKeyposeOptions o;
    o.count = count;
    auto k = timed(o, ("K = " + std::to_string(count)).c_str());
    if (k.ok()) EXPECT_EQ(k->frames.size(), static_cast<size_t>(count));
  }
  OptimalKeyposeOptions o;
  o.budget_mm = 120;
  EXPECT_TRUE(timed(o, "budget 120 mm").ok());
}

}  // namespace
}  // namespace keypose
