// The meter of a beat grid: how many beats make a bar (2, 3 or 4) and which beat is the bar's first (the
// downbeat), from the accent pattern of the beats (beat_accents.h). For every candidate bar length m and
// phase p, the beats at p mod m are compared with the others (Welch's t of their accents); the bar is the
// pattern that stands out most. Dancers count what the music accents: a waltz's bass on one, chords on two
// and three.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/rhythm/beat_accents.h"
#include "core/rhythm/onset_strength.h"

namespace keypose {

struct MeterOptions {
  BeatAccentOptions accents;
  std::vector<int> candidates = {2, 3, 4};  // bar lengths considered, each in [2, 12]
  // A bar length needs at least this many bars of beats to be judged; with fewer beats than that for every
  // candidate the result is default_beats_per_bar with phase 0 and confidence 0.
  int min_bars = 4;
  int default_beats_per_bar = 4;
  // Duple music (beats alternating strong, weak) fits both 2 and 4 beats to the bar, and the accents alone
  // rarely tell them apart (GTZAN country, 4/4: 2's contrast 4.1, 4's 2.2). Dancers count ballroom and pop
  // in fours, so a duple pattern becomes 4 (its downbeat on four's best phase) unless this is false.
  bool duple_in_fours = true;
  // Below this confidence the default bar length is taken (with its best downbeat and the low confidence):
  // for weak evidence such as a dancer's stops (meter_from_motion.h). 0: always the clearest pattern.
  double min_confidence = 0;
  // 0: the bar length is estimated. Else it is fixed (the user's choice) and only its downbeat is found.
  int fixed_beats_per_bar = 0;
};

struct MeterCandidate {
  int beats_per_bar = 0;
  int downbeat_phase = 0;  // the first beat (0-based index) that starts a bar, in [0, beats_per_bar)
  double contrast = 0;     // Welch's t of the accents at the phase against the rest (larger: clearer)
};

struct Meter {
  int beats_per_bar = 4;
  int downbeat_phase = 0;  // index of the first downbeat in the grid, in [0, beats_per_bar)
  // In [0, 1]: 1 − (the clearest other pattern's contrast / the best one's), duple (2, 4) and triple (3)
  // being the kinds compared; 0 when nothing stands out (a fixed bar length: 1 when its downbeat stands out).
  double confidence = 0;
  std::vector<MeterCandidate> candidates;  // the best phase of each bar length that could be judged
};

// accents: #beats (beat_accents). kInvalidArgument for bad options or a non-finite accent. Too few beats for
// any candidate is not an error: the default meter with confidence 0 comes back.
Result<Meter> estimate_meter(const std::vector<double>& accents, const MeterOptions& options = {});

// beat_accents(onset, beat_times, options.accents), then the meter of those accents.
Result<Meter> estimate_meter(const OnsetCurve& onset, const std::vector<double>& beat_times,
                             const MeterOptions& options = {});

}  // namespace keypose
