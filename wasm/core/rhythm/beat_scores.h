// Beat-tracking scores as mir_eval defines them (mir_eval.beat: f_measure, continuity; MIREX tempo accuracy),
// so numbers here compare with published ones.
#pragma once

#include <vector>

namespace keypose {

struct BeatScoreOptions {
  double min_beat_time_s = 5.0;     // beats before this are ignored in both lists (mir_eval.beat.trim_beats)
  double f_window_s = 0.07;         // a hit is within ± this of an annotation (each matched at most once)
  double phase_tolerance = 0.175;   // continuity: |error| / annotated interval
  double period_tolerance = 0.175;  // continuity: |1 − estimated interval / annotated interval|
};

struct BeatScores {
  double f_measure = 0, precision = 0, recall = 0;
  double cmlc = 0, cmlt = 0;  // correct metrical level: longest continuous share, total share
  double amlc = 0,
         amlt = 0;  // allowed metrical levels: best of annotations, off-beat, double, half (odd, even)
  int reference_count = 0, estimated_count = 0;  // after trimming
};

// reference, estimated: beat times in seconds, increasing. Empty lists score 0.
BeatScores beat_scores(const std::vector<double>& reference, const std::vector<double>& estimated,
                       const BeatScoreOptions& options = {});

struct TempoScores {
  bool acc1 = false;  // within tolerance of the reference
  bool acc2 = false;  // within tolerance of the reference × 1, 2, 3, ½ or ⅓
};

TempoScores tempo_scores(double estimated_bpm, double reference_bpm, double tolerance = 0.04);

}  // namespace keypose
