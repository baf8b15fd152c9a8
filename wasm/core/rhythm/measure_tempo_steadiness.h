// How steady a song's tempo is: the share of short windows whose own tempo (estimate_tempo on the window,
// same range and prior) is the song's tempo or a metrical multiple of it. A steady song keeps its tempo, or
// switches level for a while (a half-time bar, a run of eighths); a rubato one drifts to tempi that are no
// multiple. What BeatTracker::kAutomatic uses to choose between the steady and the varying-tempo DP.
#pragma once

#include <vector>

#include "core/rhythm/estimate_tempo.h"

namespace keypose {

struct TempoSteadinessOptions {
  double window_s = 6;  // long enough for a few beats at 50 BPM, short enough to see a phrase's rubato
  double hop_s = 2;
  // A window agrees when its tempo is within this share of the song's × 1, 2, 3, ½, ⅓ (mir_eval's acc2
  // levels, its 4 % widened a little for the few beats in a window), 3/2 or 2/3 (a waltz's hemiola, duple
  // against triple).
  double tolerance = 0.05;
  // kAutomatic keeps the steady DP when at least this share of windows agrees. Measured: the five steady
  // development files 0.85-1.00 (GTZAN's opening ritardando is the 0.85), the dance-with-melody songs
  // 0.55-1.00 (waltz W_14 0.545, rumba R_4 0.61, which the varying DP tracks at 1.5 and 2 times their tempo),
  // the Chopin piano 0.46. The margin to the dance songs is thin: a song just below it gets the varying DP.
  double min_share = 0.5;
};

// curve: #frames at curve_rate (the normalised onset curve); song_bpm: its tempo (estimate_tempo on all of
// it). Returns the share in [0, 1] of windows that agree; 1 when the curve is shorter than two windows
// (nothing to compare). A window without an estimate (silence) is left out.
double measure_tempo_steadiness(const std::vector<double>& curve, double curve_rate, double song_bpm,
                                const TempoOptions& tempo, const TempoSteadinessOptions& options = {});

}  // namespace keypose
