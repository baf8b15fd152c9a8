// Beat-aligned optimal keyposes: of the frames near the beats, the K whose poses rebuild the whole motion by
// linear interpolation with the least squared error (dynamic programming over the candidate frames, as in
// Roberts, Mayol-Cuevas and Alexa, "Optimal and interactive keyframe selection for motion capture" 2018,
// restricted to the beat as the method's keyposes are). A second method beside the energy one
// (extract_keyposes), which stays the method's reference.
#pragma once

#include "core/defaults/shared_defaults.h"

#include <vector>

#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct OptimalKeyposeOptions {
  int count = shared_defaults().optimal_count;  // K keyposes; 0: the fewest whose rebuild meets budget_mm
  double budget_mm =
      shared_defaults()
          .optimal_budget_mm;      // when count is 0: the largest RMS rebuild error (mm per marker) accepted
  double distance_s = 25.0 / 120;  // Diff_Dt: a keypose lies within ± this of its beat, at most one per beat
  // The dynamic programme runs over this many frames per beat window, evenly spread (fewer when K is small
  // and the table would grow past ~400 000 segments); every keypose is then moved to the best frame of its
  // window with its neighbours fixed, until none moves (so the result is optimal over the DP frames, within
  // max_gap_beats, and locally optimal over every frame).
  int frames_per_beat = 5;
  // Consecutive keyposes are at most this many beat windows apart (raised when `count` needs longer
  // stretches): it bounds the table, and a pose per two bars is what a keypose summary is for.
  int max_gap_beats = 8;
  // More DP frames (each kept if it lies in a beat window): extract_keyposes passes the energy method's
  // global and local candidates, so its keyposes are always among the choices.
  std::vector<int> candidate_frames;
};

struct OptimalKeyposes {
  std::vector<int> frames;  // increasing, each inside the take (never its first or last frame)
  std::vector<int> beats;   // the beat (index into the grid) each keypose belongs to, increasing
  double rms_mm = 0;  // RMS over frames and markers of the rebuild's distance, first and last frame kept
};

// motion.positions: #frames by 3·#markers, metres. beats.times_s: increasing, seconds from the first frame.
// The rebuild interpolates linearly between the take's first frame, the keyposes and its last frame
// (as interpolation_error). kInvalidArgument for bad options, a count larger than the beats offering a
// frame, or neither count nor budget; kNotEnoughData for fewer than 3 frames, no beat inside the take, or a
// budget no choice of one keypose per beat meets (the message gives the best reachable error).
Result<OptimalKeyposes> optimal_keyposes(const BodyMotion& motion, const BeatGrid& beats,
                                         const OptimalKeyposeOptions& options);

}  // namespace keypose
