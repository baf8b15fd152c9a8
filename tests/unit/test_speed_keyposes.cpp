#include "core/keypose/speed_keyposes.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/body/body_model.h"

namespace keypose {
namespace {

constexpr double kFps = 100;
constexpr double kPeriod = 0.6;

double ease(double u) {
  return u * u * (3 - 2 * u);
}
double stepwise(double t) {
  const double k = std::floor(t / kPeriod);
  return k + ease(t / kPeriod - k);
}

bool is_leg(const std::string& n) {
  for (const char* leg : {"KNE", "ANK", "HEE", "TOE", "MT5", "THI"})
    if (n.size() == 4 && n.substr(1) == leg) return true;
  return false;
}
bool is_hand(const std::string& n) {
  for (const char* hand : {"WRA", "WRB", "FIN"})
    if (n.size() == 4 && n.substr(1) == hand) return true;
  return false;
}

// The upper body sways forward and back in steps that stop on every beat while the legs stay planted. With
// `hands` the hands also rise and fall (relative to the trunk) in steps stopping on every beat; else they
// move continuously in circles.
BodyMotion sway(bool hands) {
  BodyMotion motion;
  motion.fps = kFps;
  const int frames = 600;
  motion.positions.resize(frames, 3 * kBodyMarkerCount);
  for (int f = 0; f < frames; ++f) {
    const double t = f / kFps, s = stepwise(t);
    const double frac = s - std::floor(s);
    const double back_and_forth = std::fmod(std::floor(s), 2.0) == 0 ? frac : 1 - frac;
    for (int m = 0; m < kBodyMarkerCount; ++m) {
      const BodyMarker& marker = body_model().markers[static_cast<size_t>(m)];
      Eigen::Vector3d p = marker.rest;
      if (!is_leg(marker.name)) p.y() += 0.15 * back_and_forth;
      if (is_hand(marker.name)) {
        if (hands) {
          p.z() += 0.3 * back_and_forth;
        } else {
          p.x() += 0.2 * std::cos(7 * t);
          p.z() += 0.2 * std::sin(7 * t);
        }
      }
      motion.positions.block<1, 3>(f, 3 * m) = p.transpose().cast<float>();
    }
  }
  return motion;
}

BeatGrid beats() {
  BeatGrid g;
  for (int k = 1; k <= 9; ++k) g.times_s.push_back(k * kPeriod);
  g.confidence.assign(g.times_s.size(), 1.0);
  return g;
}

TEST(SpeedKeyposes, CentreOfMassAndBothHandsStoppingOnTheBeatAreKeyposes) {
  auto k = speed_keyposes(sway(true), beats());
  ASSERT_TRUE(k.ok()) << k.error().message;
  EXPECT_EQ(k->speeds[kCenterOfMass].size(), 600u);
  EXPECT_EQ(k->candidates[kCenterOfMass].size(), 9u);
  EXPECT_EQ(k->candidates[kLeftHand].size(), 9u);
  EXPECT_TRUE(k->candidates[kLeftFoot].empty());  // planted feet never rise
  ASSERT_EQ(k->keyposes.size(), 9u);
  for (size_t j = 0; j < 9; ++j) {
    EXPECT_NEAR(k->keyposes[j].time_s, beats().times_s[j], 1.5 / kFps);
    EXPECT_EQ(k->keyposes[j].source, KeyposeSource::kSpeed);
  }
}

TEST(SpeedKeyposes, TheCentreOfMassStoppingAloneIsNoKeypose) {
  // The AND rule: the CoM stops on every beat but the hands keep circling and the feet never moved.
  auto k = speed_keyposes(sway(false), beats());
  ASSERT_TRUE(k.ok());
  EXPECT_EQ(k->candidates[kCenterOfMass].size(), 9u);
  EXPECT_TRUE(k->candidates[kRightHand].empty());
  EXPECT_TRUE(k->keyposes.empty());
  // Requiring no moving part turns the CoM stops into keyposes.
  SpeedKeyposeOptions o;
  o.min_moving_parts = 0;
  EXPECT_EQ(speed_keyposes(sway(false), beats(), o)->keyposes.size(), 9u);
  // Requiring three parts when only the two hands stop rejects them all.
  o.min_moving_parts = 3;
  EXPECT_TRUE(speed_keyposes(sway(true), beats(), o)->keyposes.empty());
}

TEST(SpeedKeyposes, RejectsBadInput) {
  BodyMotion m;
  m.fps = 100;
  m.positions = MatrixRXf::Zero(2, 99);
  EXPECT_EQ(speed_keyposes(m, beats()).error().code, ErrorCode::kEmptyInput);
  SpeedKeyposeOptions o;
  o.min_speed = 0;
  EXPECT_EQ(speed_keyposes(sway(true), beats(), o).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
