#include "core/keypose/compute_energy.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "core/body/body_model.h"
#include "support/test_data.h"

namespace keypose {
namespace {

// The rest pose held for `frames` frames at `fps`; `move(t, m)` returns marker m's position at time t.
template <typename Move>
BodyMotion make_motion(int frames, double fps, Move move) {
  BodyMotion motion;
  motion.fps = fps;
  motion.positions.resize(frames, 3 * kBodyMarkerCount);
  for (int f = 0; f < frames; ++f)
    for (int m = 0; m < kBodyMarkerCount; ++m)
      motion.positions.block<1, 3>(f, 3 * m) = move(f / fps, m).transpose().template cast<float>();
  return motion;
}

// The positions are a body motion's floats: a coordinate near 1 m rounds by up to 6e-8 m, so a central
// difference at 100–120 fps is off by up to ~7e-6 m/s per coordinate. Summed over 33 markers (and through the
// body frame, made of the same rounded markers), an energy that is exact in double stays within this of its
// value (measured: at most 2.5e-5 m/s, in the body frame of the turn).
constexpr double kFloatEnergy = 1e-4;  // m/s

Eigen::Vector3d rest(int m) {
  return body_model().markers[static_cast<size_t>(m)].rest;
}

TEST(ComputeEnergy, HeldPoseHasZeroEnergy) {
  const auto motion = make_motion(50, 120, [](double, int m) { return rest(m); });
  for (auto formula : {EnergyFormula::kNormOfSum, EnergyFormula::kSumOfNorms}) {
    auto e = compute_energy(motion, {EnergyWeights::kUniform, formula});
    ASSERT_TRUE(e.ok());
    ASSERT_EQ(e->global.size(), 50u);
    ASSERT_EQ(e->local.size(), 50u);
    for (size_t t = 0; t < 50; ++t) {
      EXPECT_NEAR(e->global[t], 0, 1e-12);
      EXPECT_NEAR(e->local[t], 0, 1e-12);
    }
    EXPECT_EQ(e->fps, 120);
  }
}

TEST(ComputeEnergy, TranslationShowsInGlobalNotLocal) {
  const Eigen::Vector3d v(0.5, -0.2, 0.0);  // m/s
  const auto motion = make_motion(60, 100, [&](double t, int m) { return Eigen::Vector3d(rest(m) + v * t); });
  auto uniform = compute_energy(motion, {EnergyWeights::kUniform, EnergyFormula::kSumOfNorms});
  auto sum = compute_energy(motion, {EnergyWeights::kUniform, EnergyFormula::kNormOfSum});
  auto mass = compute_energy(motion, {EnergyWeights::kMass, EnergyFormula::kSumOfNorms});
  ASSERT_TRUE(uniform.ok() && sum.ok() && mass.ok());
  for (size_t t = 0; t < 60; ++t) {
    // Every marker moves at |v|: 33·|v| with unit weights either way; the mass weights add up to 1.
    EXPECT_NEAR(uniform->global[t], 33 * v.norm(), kFloatEnergy);
    EXPECT_NEAR(sum->global[t], 33 * v.norm(), kFloatEnergy);
    EXPECT_NEAR(mass->global[t], v.norm(), kFloatEnergy);
    EXPECT_NEAR(uniform->local[t], 0, kFloatEnergy);
    EXPECT_NEAR(sum->local[t], 0, kFloatEnergy);
  }
}

TEST(ComputeEnergy, RotationInPlaceShowsInGlobalNotLocal) {
  const double omega = 2.0;  // rad/s about the vertical axis through the waist centre
  const Eigen::Vector3d c = body_model().rest_center();
  const auto motion = make_motion(80, 120, [&](double t, int m) {
    return Eigen::Vector3d(c + Eigen::AngleAxisd(omega * t, Eigen::Vector3d::UnitZ()) * (rest(m) - c));
  });
  EnergyOptions raw;  // defaults (unit weights, sum of norms) without the smoothing, which would spread the
  raw.smooth_sigma_s = 0;  // one-sided differences of the end frames into the first and last 0.2 s
  auto e = compute_energy(motion, raw);
  ASSERT_TRUE(e.ok());
  auto smoothed = compute_energy(motion);
  ASSERT_TRUE(smoothed.ok());
  // Far from the ends a constant stays constant.
  EXPECT_NEAR(smoothed->global[40], e->global[40], kFloatEnergy);
  // Expected: Σ ω · (horizontal distance of the marker from the axis); central differences of a circle
  // shorten the chord by sin(ωΔt)/(ωΔt).
  double expected = 0;
  for (int m = 0; m < kBodyMarkerCount; ++m) expected += omega * (rest(m) - c).head<2>().norm();
  const double dt = 1.0 / 120;
  expected *= std::sin(omega * dt) / (omega * dt);
  for (size_t t = 1; t + 1 < 80; ++t) {
    EXPECT_NEAR(e->global[t], expected, kFloatEnergy);
    EXPECT_NEAR(e->local[t], 0, kFloatEnergy);
  }
  EXPECT_GT(expected, 1.0);
}

TEST(ComputeEnergy, NormOfSumCancelsOppositeLimbsButSumOfNormsDoesNot) {
  const int lhand = body_model().index_of("LFIN"), rhand = body_model().index_of("RFIN");
  ASSERT_GE(lhand, 0);
  ASSERT_GE(rhand, 0);
  // Both fingers move 0.4 m/s in opposite directions along X: the momentum-like sum cancels.
  const auto motion = make_motion(40, 120, [&](double t, int m) {
    Eigen::Vector3d p = rest(m);
    if (m == lhand) p.x() -= 0.4 * t;
    if (m == rhand) p.x() += 0.4 * t;
    return p;
  });
  auto sum = compute_energy(motion, {EnergyWeights::kUniform, EnergyFormula::kNormOfSum});
  auto norms = compute_energy(motion, {EnergyWeights::kUniform, EnergyFormula::kSumOfNorms});
  ASSERT_TRUE(sum.ok() && norms.ok());
  EXPECT_NEAR(sum->global[20], 0, kFloatEnergy);
  EXPECT_NEAR(norms->global[20], 0.8, kFloatEnergy);
  EXPECT_NEAR(norms->local[20], 0.8, 1e-6);  // the waist and trunk do not move: the body frame stays put
}

TEST(ComputeEnergy, MassWeightsFollowTheBodyModel) {
  const int knee = body_model().index_of("RKNE"), thigh = body_model().index_of("LTHI");
  const auto motion = make_motion(30, 60, [&](double t, int m) {
    Eigen::Vector3d p = rest(m);
    if (m == knee || m == thigh) p.y() += 1.0 * t;
    return p;
  });
  auto e = compute_energy(motion, {EnergyWeights::kMass, EnergyFormula::kSumOfNorms});
  ASSERT_TRUE(e.ok());
  // Table 2.2: RKNE carries 0.114 of the mass, LTHI none.
  EXPECT_NEAR(e->global[15], 0.114, 1e-9);
}

TEST(ComputeEnergy, RejectsBadInput) {
  BodyMotion motion;
  motion.fps = 120;
  motion.positions = MatrixRXf::Zero(10, 12);
  EXPECT_EQ(compute_energy(motion).error().code, ErrorCode::kInvalidArgument);
  motion.positions = MatrixRXf::Zero(1, 99);
  EXPECT_EQ(compute_energy(motion).error().code, ErrorCode::kEmptyInput);
  motion.positions = MatrixRXf::Zero(10, 99);
  motion.fps = 0;
  EXPECT_EQ(compute_energy(motion).error().code, ErrorCode::kInvalidArgument);
  motion.fps = 120;
  EnergyOptions negative;
  negative.smooth_sigma_s = -0.1;
  EXPECT_EQ(compute_energy(motion, negative).error().code, ErrorCode::kInvalidArgument);
  motion.positions(3, 7) = std::nanf("");
  EXPECT_EQ(compute_energy(motion).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
