// The dance cycle of a take from its keypose sequence: the lag (in keyposes) at which the keypose poses
// repeat.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/types.h"

namespace keypose {

// Frames [start_frame, end_frame) of one cycle: end_frame is the next cycle's first keypose.
struct CycleRange {
  int start_frame = 0;
  int end_frame = 0;
  int frame_count() const { return end_frame - start_frame; }
};

struct CycleOptions {
  int min_period = 2;  // keyposes
  int max_period = 0;  // 0: half the keypose count (the cycle must be seen at least twice)
  // The shortest period whose score is within this of the best is chosen (a multiple of the true period
  // scores as well as the period itself).
  double tolerance = 0.1;
  // A "cycle" whose best score is above this does not repeat: refused (kNotEnoughData) with a message that
  // asks the user to mark one. Measured: the demo's true cycles score 0.10–0.25 (test_find_cycle), whole
  // dance-with-melody sequences 0.81–0.98 (test_compare_prototypes_real), so 0.5 ("the keyposes a period
  // apart are at most half as far apart as any two") separates them. 0 or less: never refuse.
  double max_score = 0.5;
};

struct DanceCycles {
  int period = 0;    // keyposes per cycle
  double score = 0;  // the chosen period's score (0: exact repetition; about 1: no more alike than any pair)
  std::vector<double> scores;       // [p]: score of period p (NaN outside min..max)
  std::vector<int> start_keyposes;  // index into the keypose list of every complete cycle's first keypose
  std::vector<CycleRange> cycles;   // the complete cycles: keypose c·p to keypose (c+1)·p
};

// body_positions: #frames by 3·33; keypose_frames: increasing frame indices. The score of period p is the
// mean over j of d(j, j + p) divided by the mean d over all keypose pairs, d = RMS marker distance between
// the two keypose postures (each normalised in its own body frame, so travel, heading and body size do not
// count). kNotEnoughData with fewer than 2·min_period keyposes or when the best period scores above
// options.max_score (no repeat: the message asks for a marked cycle); kInvalidArgument for frames out of
// range.
Result<DanceCycles> find_cycle(const MatrixRX& body_positions, const std::vector<int>& keypose_frames,
                               const CycleOptions& options = {});

}  // namespace keypose
