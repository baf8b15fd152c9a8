// Beat grid → a rhythmic piece of music synthesised at run time: kick on every beat, snare on the backbeats,
// hi-hats on the eighths, a bass line on the strong beats (the root on each bar's first) and a plucked
// pentatonic melody (decaying tones) that repeats every phrase. Every drum, bass and on-beat melody onset
// starts exactly at a beat time (sample-rounded).
#pragma once

#include <cstdint>

#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct MusicOptions {
  double sample_rate = 44100;    // Hz, 8000..192000
  std::uint64_t seed = 1;        // the melody
  int beats_per_bar = 4;         // snare on beats 2 and 4 of each bar (every second beat)
  int phrase_beats = 16;         // the melody repeats every this many beats (the dance cycle in the demo)
  int melody_start_beat = 0;     // beats before this carry drums and bass only (a count-in)
  double duration_s = 0;         // 0: one second after the last beat
  double max_duration_s = 1200;  // refused beyond (memory)
};

// beats.times_s must be increasing and non-negative, with at least two beats.
// Returns mono samples in [-0.9, 0.9] (peak-normalised when the mix exceeds it), at options.sample_rate.
Result<AudioSignal> synthesize_music(const BeatGrid& beats, const MusicOptions& options = {});

}  // namespace keypose
