// Beats of music whose tempo moves (rubato, ritardando, a drifting band): a dynamic programme over beat
// time × local beat interval, the discrete tempo-state model of Krebs, Böck & Widmer (2015), "An efficient
// state-space model for joint tempo and meter tracking" (ISMIR), reduced to the beat level: the tempo may
// change only from one beat to the next, at a cost that grows with the change, and the Viterbi path over the
// onset curve is the beat sequence. Written as Ellis' (2007) DP with the one period replaced by a state per
// interval, so the score is his (onset at the beats minus log² penalties) and the two paths compare.
#pragma once

#include <vector>

namespace keypose {

struct VaryingTempoOptions {
  // Beat intervals from period · 2^−range to period · 2^range (the steady DP's τ/2 .. 2τ at 1). 1.3: the
  // Chopin piano moves between 0.33 s and 0.8 s around its 0.67 s period.
  double range_octaves = 1.3;
  // Log-spaced interval states (3.5 % apart; equal rounded intervals merge). 20 scores the Chopin piano as 32
  // does (F 0.876; 16: 0.815) at 40 % of the cost.
  int steps_per_octave = 20;
  // Largest change of ln(interval) from one beat to the next (0.25: ±28 %); the state graph's edges.
  double max_change = 0.25;
  // Cost per ln²(interval / previous interval): how steadily the local tempo must move.
  double change_weight = 30;
  // Cost per ln²(interval / period): a weak pull towards the song's tempo (and so its dance prior), which
  // keeps the path from sliding to the half or double tempo.
  double tempo_weight = 0.5;
  // Every beat costs this times the curve's mean, as a beat state on a frame without an onset costs in Krebs
  // et al.'s observation model: a faster tempo must earn its extra beats with onsets above the average.
  double beat_cost = 1.5;
  // Cost of a change of metrical level (the interval halves or doubles from one beat to the next); < 0: none.
  double level_jump_cost = 3;
  // A level change lands within ± this of ln 2 (0.1: ±10 % of double or half). Measured: as ±max_change on
  // the Chopin piano (F 0.876) at 3/4 of the DP's time.
  double level_jump_window = 0.1;
};

struct VaryingTempoPath {
  std::vector<int> frames;  // beat frames, increasing
  double score = 0;         // the DP objective of the path (onset at the beats minus the penalties)
};

// local: #frames of non-negative beat evidence (the normalised, lightly smoothed onset curve); period_frames:
// the song's beat period in frames (estimate_tempo). Like the steady DP, no chain starts before the first
// frame above 1 % of the maximum; the last beat is the best-scoring end in the last longest interval. The
// intervals are on the states' lattice (3.5 % apart by default: a beat may sit a frame off an exact impulse
// train whose interval falls between two states). Empty when local is empty or period_frames < 1; options are
// assumed valid (checked by track_beats). Intervals are also kept within [shortest_frames, longest_frames]
// (the tempo range of TempoOptions).
VaryingTempoPath track_beats_varying_tempo(const std::vector<double>& local, double period_frames,
                                           const VaryingTempoOptions& options = {},
                                           double shortest_frames = 1, double longest_frames = 1e9);

}  // namespace keypose
