// The task model's segmentation (dissertation 4.2.1): a take cut at its keyposes into segments, each
// assigned its task, the segment's position in the repeating dance cycle.
#pragma once

#include <vector>

#include "core/lowdim/find_cycle.h"
#include "core/result.h"
#include "core/style/style_types.h"
#include "core/types.h"

namespace keypose {

struct SegmentTaskOptions {
  // Segments per cycle; 0 finds it with lowdim/find_cycle (the lag at which the keypose postures repeat).
  int period = 0;
  CycleOptions cycle;  // for find_cycle when period is 0
  // The task of each segment as the user or an annotation gives it (one per keypose interval, each >= 0);
  // when not empty it overrides the cycle and the cycle index counts the recurrences of each task.
  std::vector<int> tasks;
};

// body_positions: #frames by 3·33; keypose_frames: increasing. Segment s runs from keypose s to keypose s + 1
// (both included), task s mod period and cycle s div period: the cycle starts at the first keypose, as in
// find_cycle. kNotEnoughData with fewer than two keyposes (or too few for find_cycle), kInvalidArgument for
// frames out of range or not increasing, or a task list of the wrong length.
Result<std::vector<TaskSegment>> segment_tasks(const MatrixRX& body_positions,
                                               const std::vector<int>& keypose_frames,
                                               const SegmentTaskOptions& options = {});

}  // namespace keypose
