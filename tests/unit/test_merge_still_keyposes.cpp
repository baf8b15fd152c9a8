#include "core/keypose/merge_still_keyposes.h"

#include <cmath>

#include <gtest/gtest.h>

namespace keypose {
namespace {

// Four markers; the hand (marker 0) moves between held poses: still 0..99, up 100..149, held 150..299 (a
// freeze), down 300..349, still 350..449, sideways 450..499, still to the end (599).
// As a body motion's floats.
MatrixRXf holds_and_moves(double jitter_m = 0) {
  MatrixRX p = MatrixRX::Zero(600, 12);
  for (int t = 0; t < 600; ++t) {
    double z = 0, x = 0;
    if (t >= 100 && t < 150) z = (t - 100) / 50.0;
    if (t >= 150 && t < 300) z = 1;
    if (t >= 300 && t < 350) z = 1 - (t - 300) / 50.0;
    if (t >= 450) x = std::min(1.0, (t - 450) / 50.0);
    p(t, 0) = x;
    p(t, 2) = z;
    for (int m = 1; m < 4; ++m) p(t, 3 * m) = m;
    if (jitter_m > 0) p(t, 4) += jitter_m * ((t * 7919) % 13 - 6) / 6.0;  // one marker's jitter
  }
  return p.cast<float>();
}

Keypose at(int frame, int beat) {
  return {frame, frame / 100.0, beat, KeyposeSource::kGlobal};
}

TEST(MergeStillKeyposes, AHeldFreezeIsOneKeypose) {
  const auto k =
      merge_still_keyposes(holds_and_moves(), {at(150, 3), at(200, 4), at(260, 5), at(400, 8)}, 0.03);
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k[0].frame, 150);  // the first of the held run: where the pose is reached
  EXPECT_EQ(k[0].beat, 3);
  EXPECT_EQ(k[1].frame, 400);
}

TEST(MergeStillKeyposes, ThePoseTheTakeStartsOrEndsInIsNoKeypose) {
  const auto k = merge_still_keyposes(holds_and_moves(),
                                      {at(20, 0), at(60, 1), at(200, 4), at(400, 8), at(550, 11)}, 0.03);
  ASSERT_EQ(k.size(), 2u);  // 20 and 60 stand still from the first frame, 550 to the last
  EXPECT_EQ(k[0].frame, 200);
  EXPECT_EQ(k[1].frame, 400);
}

TEST(MergeStillKeyposes, MotionBetweenKeyposesKeepsThemApart) {
  // 200 and 400 have the same pose on both sides of the move down at 300: a move away and back is motion.
  const auto k = merge_still_keyposes(holds_and_moves(), {at(200, 4), at(400, 8)}, 0.03);
  EXPECT_EQ(k.size(), 2u);
}

TEST(MergeStillKeyposes, OneMarkersJitterIsNotMotion) {
  // One of four markers jitters within ±2.5 cm (5 cm peak to peak, 2.5 cm RMS): still at 3 cm, motion at 1
  // cm.
  EXPECT_EQ(merge_still_keyposes(holds_and_moves(0.025), {at(150, 3), at(260, 5)}, 0.03).size(), 1u);
  EXPECT_EQ(merge_still_keyposes(holds_and_moves(0.025), {at(150, 3), at(260, 5)}, 0.01).size(), 2u);
}

TEST(MergeStillKeyposes, ZeroThresholdKeepsEveryKeypose) {
  EXPECT_EQ(merge_still_keyposes(holds_and_moves(), {at(20, 0), at(150, 3), at(200, 4)}, 0).size(), 3u);
}

}  // namespace
}  // namespace keypose
