#include "core/synth/choreography.h"

#include <algorithm>
#include <cassert>
#include <initializer_list>
#include <utility>

#include "core/synth/synth_options.h"

namespace keypose {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// A pose from (angle, degrees) pairs; unnamed angles are zero.
JointAngles degrees(std::initializer_list<std::pair<JointAngle, double>> values) {
  JointAngles a{};
  for (const auto& [joint, deg] : values) a[joint] = deg * kDeg;
  return a;
}

// The same figure to the other side: arms and legs swap, lateral and vertical-axis rotations change sign.
JointAngles mirror_pose(const JointAngles& a) {
  JointAngles m = a;
  for (int k = 0; k < 4; ++k) std::swap(m[kRShoulderElevation + k], m[kLShoulderElevation + k]);
  for (int k = 0; k < 4; ++k) std::swap(m[kRHipFlex + k], m[kLHipFlex + k]);
  for (JointAngle j : {kTrunkSide, kTrunkTwist, kHeadSide, kHeadTwist}) m[j] = -m[j];
  return m;
}

// Eight keyposes of one cycle. Knee bends come with half as much hip flexion and ankle dorsiflexion, which
// keeps the feet flat under the body.
std::vector<ChoreographyKeypose> designed_keyposes() {
  std::vector<ChoreographyKeypose> k;
  k.push_back({"clap_front",
               degrees({{kTrunkFlex, 8},
                        {kHeadFlex, 10},
                        {kRShoulderElevation, 55},
                        {kRShoulderPlane, 85},
                        {kRElbowFlex, 70},
                        {kLShoulderElevation, 55},
                        {kLShoulderPlane, 85},
                        {kLElbowFlex, 70},
                        {kRKneeFlex, 14},
                        {kRHipFlex, 7},
                        {kRAnkleFlex, 7},
                        {kLKneeFlex, 14},
                        {kLHipFlex, 7},
                        {kLAnkleFlex, 7}}),
               0.12, 0.0});
  k.push_back({"reach_up_right",
               degrees({{kTrunkSide, 10},
                        {kTrunkTwist, -15},
                        {kHeadTwist, -20},
                        {kHeadFlex, -10},
                        {kRShoulderElevation, 140},
                        {kRShoulderPlane, 30},
                        {kRShoulderTwist, 40},
                        {kRElbowFlex, 15},
                        {kLShoulderElevation, 70},
                        {kLShoulderPlane, 100},
                        {kLElbowFlex, 95},
                        {kRHipAbduction, 12},
                        {kRKneeFlex, 10},
                        {kRHipFlex, 5},
                        {kRAnkleFlex, 5},
                        {kLKneeFlex, 10},
                        {kLHipFlex, 5},
                        {kLAnkleFlex, 5}}),
               0.15, -0.35});
  k.push_back({"reach_up_left", mirror_pose(k.back().angles), 0.15, 0.35});
  k.push_back({"push_down",
               degrees({{kTrunkFlex, 22},
                        {kHeadFlex, 15},
                        {kRShoulderElevation, 35},
                        {kRShoulderPlane, 25},
                        {kRElbowFlex, 5},
                        {kLShoulderElevation, 35},
                        {kLShoulderPlane, 25},
                        {kLElbowFlex, 5},
                        {kRKneeFlex, 38},
                        {kRHipFlex, 24},
                        {kRAnkleFlex, 16},
                        {kLKneeFlex, 38},
                        {kLHipFlex, 24},
                        {kLAnkleFlex, 16}}),
               0.05, 0.0});
  k.push_back({"right_knee_lift",
               degrees({{kTrunkTwist, 15},
                        {kRShoulderElevation, 90},
                        {kRShoulderTwist, 90},
                        {kRElbowFlex, 85},
                        {kLShoulderElevation, 80},
                        {kLShoulderPlane, 70},
                        {kLElbowFlex, 70},
                        {kRHipFlex, 45},
                        {kRKneeFlex, 60},
                        {kLKneeFlex, 12},
                        {kLHipFlex, 6},
                        {kLAnkleFlex, 6}}),
               0.15, 0.2});
  k.push_back({"left_knee_lift", mirror_pose(k.back().angles), 0.15, -0.2});
  k.push_back({"open_up_to_centre",
               degrees({{kTrunkFlex, -6},
                        {kHeadFlex, -18},
                        {kRShoulderElevation, 150},
                        {kRShoulderPlane, 20},
                        {kRShoulderTwist, 45},
                        {kRElbowFlex, 25},
                        {kLShoulderElevation, 150},
                        {kLShoulderPlane, 20},
                        {kLShoulderTwist, 45},
                        {kLElbowFlex, 25},
                        {kRHipFlex, 18},
                        {kRKneeFlex, 4},
                        {kRAnkleFlex, 15},
                        {kLKneeFlex, 14},
                        {kLHipFlex, 7},
                        {kLAnkleFlex, 7}}),
               0.10, 1.0});
  k.push_back({"bow_hands_on_hips",
               degrees({{kTrunkFlex, 32},
                        {kHeadFlex, 20},
                        {kRShoulderElevation, 40},
                        {kRShoulderPlane, -30},
                        {kRShoulderTwist, 60},
                        {kRElbowFlex, 110},
                        {kLShoulderElevation, 40},
                        {kLShoulderPlane, -30},
                        {kLShoulderTwist, 60},
                        {kLElbowFlex, 110},
                        {kRKneeFlex, 10},
                        {kRHipFlex, 5},
                        {kRAnkleFlex, 5},
                        {kLKneeFlex, 10},
                        {kLHipFlex, 5},
                        {kLAnkleFlex, 5}}),
               0.08, 0.0});
  return k;
}

}  // namespace

Choreography make_choreography(int keyposes_per_cycle) {
  assert(keyposes_per_cycle >= 2 && keyposes_per_cycle <= 16);
  const std::vector<ChoreographyKeypose> designed = designed_keyposes();
  Choreography c;
  c.ready = degrees({{kRShoulderElevation, 8},
                     {kRElbowFlex, 12},
                     {kLShoulderElevation, 8},
                     {kLElbowFlex, 12},
                     {kRKneeFlex, 6},
                     {kRHipFlex, 3},
                     {kRAnkleFlex, 3},
                     {kLKneeFlex, 6},
                     {kLHipFlex, 3},
                     {kLAnkleFlex, 3}});
  const int n = static_cast<int>(designed.size());
  for (int i = 0; i < keyposes_per_cycle; ++i) {
    ChoreographyKeypose k = designed[i % n];
    if (i >= n) {
      k.name += "_mirrored";
      k.angles = mirror_pose(k.angles);
      k.facing_rad = -k.facing_rad;
    }
    c.keyposes.push_back(std::move(k));
  }
  return c;
}

PerformerStyle performer_style(int performer, std::uint64_t seed, double max_timing_offset_s) {
  SynthRandom rng(seed, 1000 + static_cast<std::uint64_t>(performer));
  auto normal_clipped = [&](double sd) { return sd * std::clamp(rng.normal(), -2.5, 2.5); };
  PerformerStyle s;
  s.body.height_scale = rng.uniform(0.9, 1.1);
  s.body.trunk_ratio = rng.uniform(0.94, 1.06);
  s.body.shoulder_ratio = rng.uniform(0.92, 1.08);
  s.body.arm_ratio = rng.uniform(0.94, 1.06);
  s.body.leg_ratio = rng.uniform(0.94, 1.06);
  s.body.hip_ratio = rng.uniform(0.92, 1.08);
  s.body.head_ratio = rng.uniform(0.95, 1.05);
  s.timing_offset_s = rng.uniform(-max_timing_offset_s, max_timing_offset_s);
  s.amplitude = rng.uniform(0.85, 1.15);
  s.sharpness = rng.uniform(1.8, 3.0);
  s.bounce_rad = rng.uniform(0.08, 0.22);
  s.step_scale = rng.uniform(0.85, 1.15);
  // The personal posture: a slight stoop or lean, a head held a little down or tilted, elbows and knees more
  // or less bent, arms held a little further out.
  JointAngles& p = s.posture;
  p[kTrunkFlex] = normal_clipped(0.05);
  p[kTrunkSide] = normal_clipped(0.025);
  p[kHeadFlex] = normal_clipped(0.06);
  p[kHeadSide] = normal_clipped(0.04);
  const double arms_out = normal_clipped(0.06);
  p[kRShoulderElevation] = arms_out + normal_clipped(0.02);
  p[kLShoulderElevation] = arms_out + normal_clipped(0.02);
  const double elbows = rng.uniform(-0.05, 0.15);
  p[kRElbowFlex] = elbows;
  p[kLElbowFlex] = elbows;
  const double knees = rng.uniform(0.0, 0.1);
  for (JointAngle j : {kRKneeFlex, kLKneeFlex}) p[j] = knees;
  for (JointAngle j : {kRHipFlex, kLHipFlex, kRAnkleFlex, kLAnkleFlex}) p[j] = knees / 2;
  return s;
}

}  // namespace keypose
