#include "core/rhythm/count_beats.h"

#include <string>

namespace keypose {

Result<BeatCounts> count_beats(int beat_count, int beats_per_bar, int downbeat_phase) {
  if (beat_count < 0)
    return make_error(ErrorCode::kInvalidArgument, "count beats: the beat count must not be negative");
  if (beats_per_bar < 1 || beats_per_bar > 12)
    return make_error(ErrorCode::kInvalidArgument, "count beats: a bar must have 1 to 12 beats (got " +
                                                       std::to_string(beats_per_bar) + ")");
  if (downbeat_phase < 0 || downbeat_phase >= beats_per_bar)
    return make_error(ErrorCode::kInvalidArgument, "count beats: the downbeat phase must be in [0, " +
                                                       std::to_string(beats_per_bar) + ") (got " +
                                                       std::to_string(downbeat_phase) + ")");
  BeatCounts out;
  out.bars.reserve(beat_count);
  out.counts.reserve(beat_count);
  for (int i = 0; i < beat_count; ++i) {
    // Shifted by one whole bar so that the division never sees a negative number.
    const int shifted = i - downbeat_phase + beats_per_bar;
    out.bars.push_back(shifted / beats_per_bar);
    out.counts.push_back(shifted % beats_per_bar + 1);
  }
  return out;
}

}  // namespace keypose
