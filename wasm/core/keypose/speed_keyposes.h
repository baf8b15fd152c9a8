// The earlier method as a baseline (section 2.2.2–2.2.3, Shiratori et al.): speeds of the hands (body frame),
// the feet and the centre of mass (global); a keypose where the centre of mass and at least two moving parts
// stop together near a beat.
#pragma once

#include <array>
#include <vector>

#include "core/keypose/extract_keyposes.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

enum SpeedPart { kLeftHand, kRightHand, kLeftFoot, kRightFoot, kCenterOfMass, kSpeedPartCount };

// Speed thresholds are relative to each part's mean speed over the take (the earlier method gave no numbers;
// relative ones transfer between takes like the energy thresholds do).
struct SpeedKeyposeOptions {
  double min_speed = 0.5;    // hands, CoM: a candidate is a local minimum below this · mean speed
  double max_speed = 1.0;    // hands, CoM: the maximum between two candidates must exceed this · mean speed
  double foot_moving = 0.5;  // feet: a rise/fall is where the speed crosses this · mean speed
  double foot_length_m = 0.05;     // feet: the area (distance moved) between rise and fall must exceed this
  double distance_s = 25.0 / 120;  // a candidate is kept for a beat within ± this
  int min_moving_parts = 2;        // besides the CoM, at least this many of hands and feet must stop
};

struct SpeedKeyposes {
  std::array<std::vector<double>, kSpeedPartCount> speeds;   // m/s per frame, in SpeedPart order
  std::array<std::vector<int>, kSpeedPartCount> candidates;  // frames, before the beat refinement
  std::vector<Keypose> keyposes;                             // source kSpeed, frame = the CoM candidate
};

// motion.positions: #frames by 3·33 in body-model order. kEmptyInput for fewer than 3 frames,
// kInvalidArgument for a bad shape, frame rate or options.
Result<SpeedKeyposes> speed_keyposes(const BodyMotion& motion, const BeatGrid& beats,
                                     const SpeedKeyposeOptions& options = {});

}  // namespace keypose
