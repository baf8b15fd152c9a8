// The dance of the built-in demo: a table of keyposes as joint angles (a bon-odori-like circle dance: claps,
// reaches to the sides and up, knee bends and steps, travelling counter-clockwise around the floor), and each
// performer's individual body and style drawn from the seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/synth/pose_body.h"

namespace keypose {

struct ChoreographyKeypose {
  std::string name;
  JointAngles angles{};   // radians
  double advance_m = 0;   // distance travelled along the circle in the move that arrives at this keypose
  double facing_rad = 0;  // heading relative to the direction of travel (+ turns towards the circle's centre)
};

struct Choreography {
  JointAngles ready{};  // the pose before the first and after the last keypose (not a keypose)
  std::vector<ChoreographyKeypose> keyposes;  // one cycle, in order; the cycle repeats
};

// keyposes_per_cycle in 2..16: the first n of the eight designed keyposes; beyond eight the designed ones
// come again mirrored left/right (as folk dances repeat a figure to the other side). Asserts the range.
Choreography make_choreography(int keyposes_per_cycle);

// How one performer dances the choreography.
struct PerformerStyle {
  BodyProportions body;
  double timing_offset_s = 0;  // constant lead (<0) or lag (>0) relative to the beat
  double amplitude = 1;        // scales every keypose's angles away from the ready pose
  JointAngles posture{};       // personal offset added to every pose, radians
  double sharpness = 2.4;      // exponent of the ease between keyposes: larger lingers longer at the keyposes
                               // and moves faster between them (sharper transitions)
  double bounce_rad = 0.15;    // extra knee/hip bend in the middle of each move (the folk-dance dip)
  double step_scale = 1;       // scales the travel distance
  double angle_jitter_rad = 0.03;  // standard deviation of the per-keypose variation between cycles
};

// Deterministic from (performer, seed). Performer 0..n-1. max_timing_offset_s bounds |timing_offset_s|.
PerformerStyle performer_style(int performer, std::uint64_t seed, double max_timing_offset_s);

}  // namespace keypose
