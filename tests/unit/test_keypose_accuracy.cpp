#include "core/keypose/keypose_accuracy.h"

#include <cmath>

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(KeyposeAccuracy, PrecisionAndRecallWithOneToOneMatching) {
  // 1 ↔ 1.05 and 3 ↔ 3.0; 3.02 may not match 3 a second time; 2.5 and 10 are false.
  const AccuracyScores s = keypose_accuracy({1, 2, 3, 4}, {1.05, 2.5, 3.0, 3.02, 10}, 0.1);
  EXPECT_EQ(s.reference_count, 4);
  EXPECT_EQ(s.extracted_count, 5);
  EXPECT_EQ(s.matched, 2);
  EXPECT_DOUBLE_EQ(s.precision, 2.0 / 5);
  EXPECT_DOUBLE_EQ(s.recall, 2.0 / 4);
  EXPECT_NEAR(s.f_measure, 2 * 0.4 * 0.5 / 0.9, 1e-12);
}

TEST(KeyposeAccuracy, MatchingIsMaximumAndOrderFree) {
  // Greedy-nearest would pair 1.1 with 1.15 and leave 1.0 and 1.2 unmatched; the maximum matching pairs both.
  const AccuracyScores s = keypose_accuracy({1.15, 1.0}, {1.2, 1.1}, 0.12);
  EXPECT_EQ(s.matched, 2);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_EQ(keypose_accuracy({1.0}, {1.1001}, 0.1).matched, 0);
  EXPECT_EQ(keypose_accuracy({1.0}, {1.1001}, 0.2).matched, 1);
}

TEST(KeyposeAccuracy, EmptySidesScoreZero) {
  const AccuracyScores none = keypose_accuracy({1, 2}, {}, 0.1);
  EXPECT_EQ(none.precision, 0);
  EXPECT_EQ(none.recall, 0);
  EXPECT_EQ(none.f_measure, 0);
  EXPECT_EQ(keypose_accuracy({}, {1}, 0.1).precision, 0);
}

TEST(KeyposeAccuracy, SweepVariesTheGlobalThresholds) {
  // Global curve: at 10 with dips at beats 1, 2, 3 down to 1, 3.5 and 6; the local curve has no valleys.
  const double fps = 100;
  EnergyCurves e;
  e.fps = fps;
  for (int t = 0; t < 400; ++t) {
    double v = 10;
    const double dips[3][2] = {{1.0, 9.0}, {2.0, 6.5}, {3.0, 4.0}};
    for (const auto& d : dips) v -= d[1] * std::max(0.0, 1 - std::abs(t / fps - d[0]) / 0.1);
    e.global.push_back(v);
    e.local.push_back(10 + 0.001 * t);
  }
  KeyposeOptions base;
  base.global.scale = base.local.scale = EnergyScale::kNone;
  SweepOptions sweep;
  sweep.primes = {1.5, 4, 7};
  sweep.heights = {100};  // the height test never passes: the prime threshold alone decides
  sweep.heights_at_base_prime = {3, 5, 7};
  auto rows = sweep_thresholds(e, {1.0, 2.0, 3.0}, {1.0, 2.0, 3.0}, base, sweep);
  ASSERT_TRUE(rows.ok());
  ASSERT_EQ(rows->size(), 6u);
  EXPECT_EQ((*rows)[0].global_only.matched, 1);  // Th_Pr 1.5: only the minimum of 1
  EXPECT_EQ((*rows)[1].global_only.matched, 2);  // 4: also 3.5
  EXPECT_EQ((*rows)[2].global_only.matched, 3);  // 7: all
  EXPECT_DOUBLE_EQ((*rows)[2].global_only.precision, 1.0);
  // At Th_Pr 2.5: the minimum of 1 by prime; rises 6.5 and 4 against heights 3, 5, 7.
  EXPECT_EQ((*rows)[3].prime_threshold, 2.5);
  EXPECT_EQ((*rows)[3].global_only.matched, 3);
  EXPECT_EQ((*rows)[4].global_only.matched, 2);
  EXPECT_EQ((*rows)[5].global_only.matched, 1);
  EXPECT_EQ((*rows)[5].combined.matched, 1);  // the local curve adds nothing
}

}  // namespace
}  // namespace keypose
