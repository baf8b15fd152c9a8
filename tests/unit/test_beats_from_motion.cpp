#include "core/rhythm/beats_from_motion.h"

#include <cmath>

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(BeatsFromMotion, StopsOfAPeriodicMotionAreItsBeats) {
  // Energy that dips to zero every 0.6 s (a dancer stopping on the beat), at 60 fps for 20 s.
  EnergyCurves energy;
  energy.fps = 60;
  for (int t = 0; t < 1200; ++t) {
    const double phase = std::fmod(t / 60.0, 0.6) / 0.6;
    energy.global.push_back(std::sin(M_PI * phase) * std::sin(M_PI * phase));
  }
  energy.local = energy.global;
  auto beats = beats_from_motion(energy);
  ASSERT_TRUE(beats.ok()) << beats.error().message;
  EXPECT_EQ(beats->source, BeatSource::kMotion);
  EXPECT_NEAR(beats->tempo_bpm, 100, 2);
  // Every beat sits at a stop (a multiple of 0.6 s), not between stops.
  for (double t : beats->times_s) {
    const double off = std::fmod(t, 0.6);
    EXPECT_LT(std::min(off, 0.6 - off), 0.05) << t;
  }
}

TEST(BeatsFromMotion, EmptyEnergyIsAClearError) {
  auto beats = beats_from_motion(EnergyCurves{});
  ASSERT_FALSE(beats.ok());
  EXPECT_EQ(beats.error().code, ErrorCode::kEmptyInput);
}

}  // namespace
}  // namespace keypose
