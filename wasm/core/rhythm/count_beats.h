// Dancers' counts: each beat of a grid as (bar, count), "bar 5 · 1", from the meter (estimate_meter.h).
#pragma once

#include <vector>

#include "core/result.h"

namespace keypose {

struct BeatCounts {
  std::vector<int> bars;  // #beats: 1 for the bar that starts at the first downbeat; 0 for a pickup before it
  std::vector<int> counts;  // #beats: 1 .. beats_per_bar, 1 on every downbeat
};

// Beat i (0-based) is count ((i − downbeat_phase) mod beats_per_bar) + 1 of bar
// floor((i − downbeat_phase) / beats_per_bar) + 1: beats before the first downbeat are the last counts of bar
// 0. kInvalidArgument for beat_count < 0, beats_per_bar outside [1, 12] or a phase outside [0,
// beats_per_bar).
Result<BeatCounts> count_beats(int beat_count, int beats_per_bar, int downbeat_phase);

}  // namespace keypose
