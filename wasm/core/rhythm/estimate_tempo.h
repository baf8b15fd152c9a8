// Average beat period from the autocorrelation of an onset curve (dissertation §2.2.1, Assumption 2), with a
// tempo range and a log-Gaussian prior so that the half or double tempo is not chosen for the beat.
#pragma once

#include <vector>

#include "core/defaults/shared_defaults.h"
#include "core/result.h"

namespace keypose {

struct TempoOptions {
  double min_bpm = shared_defaults().min_bpm;  // search range of the beat rate (50-220, shared/defaults.json)
  double max_bpm = shared_defaults().max_bpm;
  // Log-Gaussian prior on the beat rate: weight exp(−½ (log2(bpm / prior_bpm) / prior_octaves)²).
  // prior_octaves <= 0 switches it off. 120 BPM ± 0.6 octave (measured): one octave let a strongly accented
  // 2/4 guitar at 120 BPM fall to 60; waltzes at 84 and cha-chas at 125 stay right; prior 100 took a 3/4 at
  // 140 BPM for 93.
  double prior_bpm = shared_defaults().prior_bpm;
  double prior_octaves = shared_defaults().prior_octaves;
  // Adds the autocorrelation at 2 and 3 periods (half and third weight): a beat that the bar and the half bar
  // confirm wins over the off-beat eighths. 0 uses the plain autocorrelation.
  double harmonic_weight = 0.5;
  int max_candidates = 5;
};

struct TempoCandidate {
  double bpm = 0;
  double period_s = 0;
  double score = 0;  // weighted autocorrelation relative to the best candidate (1)
};

struct TempoEstimate {
  double bpm = 0;
  double period_frames = 0;                // beat period in frames of the curve (fractional)
  std::vector<TempoCandidate> candidates;  // best first; candidates[0] is the estimate
};

// curve: #frames at curve_rate frames per second (any non-negative strength: onsets, motion energy).
// kNotEnoughData when the curve is shorter than two of the longest periods or has no variation;
// kInvalidArgument for a bad rate or range.
Result<TempoEstimate> estimate_tempo(const std::vector<double>& curve, double curve_rate,
                                     const TempoOptions& options = {});

}  // namespace keypose
