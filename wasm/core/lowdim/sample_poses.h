// The poses an eigen prototype is built from: the keyposes of one cycle, or as many uniformly spaced poses of
// the same cycle (the method's baseline, dissertation 3.3.1 before eq. 3.11).
#pragma once

#include <vector>

#include "core/lowdim/find_cycle.h"
#include "core/types.h"

namespace keypose {

// The keypose frames inside [cycle.start_frame, cycle.end_frame), in order.
std::vector<int> keypose_frames_in_cycle(const std::vector<int>& keypose_frames, const CycleRange& cycle);

// count frames at equal intervals over the cycle: start + (i + phase)·length/count, i = 0..count-1, rounded
// down. phase in [0, 1) is the offset as a share of the interval. Phase 0 starts at the cycle's first frame,
// which is its first keypose when the cycle comes from find_cycle: with keyposes evenly spaced in time (as in
// the demo, a keypose every second beat at a near-constant tempo) that grid lands on the keyposes themselves
// and the baseline is no baseline. compare_prototypes therefore samples midway (phase 0.5) by default.
std::vector<int> uniform_frames_in_cycle(const CycleRange& cycle, int count, double phase = 0.5);

// The rows `frames - first_frame` of positions: #frames.size() by positions.cols(). Asserts the range.
MatrixRX gather_poses(const MatrixRX& positions, const std::vector<int>& frames, int first_frame = 0);

}  // namespace keypose
