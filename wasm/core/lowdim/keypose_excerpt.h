// The stretch of a take that stands for it when it need not repeat (a researcher's own dance as a perception
// study's stimulus, where find_cycle would refuse a "cycle" that does not recur): from its first keypose to
// its `keyposes`-th, or the whole take when it has fewer than two keyposes. The study designer, each
// participant's browser and the exhibit all ask the core for it, so the stimuli they rebuild agree.
#pragma once

#include <vector>

#include "core/lowdim/find_cycle.h"

namespace keypose {

// keypose_frames: increasing; frame_count: the take's frames; keyposes >= 2.
CycleRange keypose_excerpt(const std::vector<int>& keypose_frames, int frame_count, int keyposes);

}  // namespace keypose
