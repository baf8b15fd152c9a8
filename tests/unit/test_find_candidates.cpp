#include "core/keypose/find_candidates.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace keypose {
namespace {

constexpr double kFps = 100;

struct Dip {
  double time_s;
  double depth;  // below the level of 10
};

// A flat curve at 10 with triangular dips (0.1 s half-width), each with its minimum exactly on a frame.
std::vector<double> curve(const std::vector<Dip>& dips, double duration_s = 4) {
  std::vector<double> e(static_cast<size_t>(duration_s * kFps));
  for (size_t t = 0; t < e.size(); ++t) {
    double v = 10;
    for (const Dip& d : dips) v -= d.depth * std::max(0.0, 1 - std::abs(t / kFps - d.time_s) / 0.1);
    e[t] = v;
  }
  return e;
}

CandidateOptions raw() {  // the thresholds in the curve's own units
  CandidateOptions o;
  o.scale = EnergyScale::kNone;
  return o;
}

TEST(FindCandidates, PrimeThresholdAcceptsALowMinimum) {
  auto c = find_candidates(curve({{1.0, 8.0}}), kFps, {1.0}, raw());  // minimum 2 ≤ 2.5
  ASSERT_TRUE(c.ok());
  ASSERT_EQ(c->size(), 1u);
  EXPECT_EQ((*c)[0].frame, 100);
  EXPECT_EQ((*c)[0].beat, 0);
  EXPECT_TRUE((*c)[0].by_prime);
  EXPECT_NEAR((*c)[0].energy, 2.0, 1e-9);
}

TEST(FindCandidates, HeightThresholdAcceptsADeepValleyAbovePrime) {
  // Minimum 3 > 2.5 but a rise of 7 ≥ 4.8 on both sides.
  auto c = find_candidates(curve({{1.0, 7.0}}), kFps, {1.0}, raw());
  ASSERT_TRUE(c.ok());
  ASSERT_EQ(c->size(), 1u);
  EXPECT_FALSE((*c)[0].by_prime);
  EXPECT_NEAR((*c)[0].rise, 7.0, 1e-9);
  // A shallow valley (minimum 6, rise 4 < 4.8) is no candidate; lowering the height threshold admits it.
  auto shallow = find_candidates(curve({{1.0, 4.0}}), kFps, {1.0}, raw());
  ASSERT_TRUE(shallow.ok());
  EXPECT_TRUE(shallow->empty());
  CandidateOptions lower = raw();
  lower.height_threshold = 3.9;
  EXPECT_EQ(find_candidates(curve({{1.0, 4.0}}), kFps, {1.0}, lower)->size(), 1u);
  // Raising the prime threshold admits it too.
  CandidateOptions prime = raw();
  prime.prime_threshold = 6.5;
  EXPECT_TRUE((*find_candidates(curve({{1.0, 4.0}}), kFps, {1.0}, prime))[0].by_prime);
}

TEST(FindCandidates, DistanceThresholdBoundsTheSearchAroundTheBeat) {
  const auto e = curve({{1.3, 9.0}});
  CandidateOptions o = raw();
  o.distance_s = 0.2;
  EXPECT_TRUE(find_candidates(e, kFps, {1.0}, o)->empty());
  o.distance_s = 0.35;
  auto c = find_candidates(e, kFps, {1.0}, o);
  ASSERT_EQ(c->size(), 1u);
  EXPECT_EQ((*c)[0].frame, 130);
}

TEST(FindCandidates, IntervalThresholdSeparatesConsecutiveCandidates) {
  const auto e = curve({{1.0, 9.0}, {1.25, 9.0}, {2.0, 9.0}});
  CandidateOptions o = raw();
  o.distance_s = 0.05;
  o.interval_s = 50.0 / 120;
  auto c = find_candidates(e, kFps, {1.0, 1.25, 2.0}, o);
  ASSERT_EQ(c->size(), 2u);
  EXPECT_EQ((*c)[0].frame, 100);
  EXPECT_EQ((*c)[1].frame, 200);
  EXPECT_EQ((*c)[1].beat, 2);
  o.interval_s = 0.2;
  EXPECT_EQ(find_candidates(e, kFps, {1.0, 1.25, 2.0}, o)->size(), 3u);
}

TEST(FindCandidates, TheLowestLocalMinimumInTheWindowWins) {
  auto c = find_candidates(curve({{0.9, 6.0}, {1.12, 9.5}}), kFps, {1.0}, raw());
  ASSERT_EQ(c->size(), 1u);
  EXPECT_EQ((*c)[0].frame, 112);
}

TEST(FindCandidates, AFallingSlopeIsNoMinimumEvenBelowPrime) {
  std::vector<double> e(300);
  for (size_t t = 0; t < e.size(); ++t) e[t] = 2.0 - t * 0.005;  // below Th_Pr everywhere, never a minimum
  EXPECT_TRUE(find_candidates(e, kFps, {1.0}, raw())->empty());
}

TEST(FindCandidates, ScaledThresholdsDoNotDependOnTheCurvesUnits) {
  auto e = curve({{1.0, 8.0}, {2.0, 4.0}, {3.0, 7.5}});
  const std::vector<double> beats{1.0, 2.0, 3.0};
  auto a = find_candidates(e, kFps, beats);  // default: scaled to a mean of 10
  for (double& v : e) v *= 1234.5;
  auto b = find_candidates(e, kFps, beats);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->size(), b->size());
  ASSERT_FALSE(a->empty());
  for (size_t k = 0; k < a->size(); ++k) {
    EXPECT_EQ((*a)[k].frame, (*b)[k].frame);
    EXPECT_NEAR((*a)[k].energy, (*b)[k].energy, 1e-9);
  }
  // The mean of this curve is just under 10, so the scale is nearly the identity.
  EXPECT_NEAR(energy_unit(curve({}), CandidateOptions{}), 1.0, 1e-12);
}

TEST(FindCandidates, LocalDefaultsAreTheMethods) {
  const CandidateOptions g, l = local_candidate_options();
  EXPECT_EQ(g.prime_threshold, 2.5);
  EXPECT_EQ(g.height_threshold, 4.8);
  EXPECT_EQ(l.prime_threshold, 1.5);
  EXPECT_EQ(l.height_threshold, 5.4);
  EXPECT_NEAR(g.distance_s, 25.0 / 120, 1e-12);
  EXPECT_NEAR(g.interval_s, 50.0 / 120, 1e-12);
}

TEST(FindCandidates, RejectsBadOptions) {
  const auto e = curve({});
  CandidateOptions o;
  o.distance_s = -1;
  EXPECT_EQ(find_candidates(e, kFps, {1.0}, o).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(find_candidates(e, 0, {1.0}).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(find_candidates(e, kFps, {2.0, 1.0}).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
