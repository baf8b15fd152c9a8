// Keypose candidates on one energy curve (Algorithms 1 and 2 of the method), one call per coordinate system.
#pragma once

#include <vector>

#include "core/defaults/shared_defaults.h"
#include "core/result.h"

namespace keypose {

// How the energy is made scale-free before the thresholds apply. The method's thresholds are in its own
// (unstated) energy units; here they are in units of `scale_level`-ths of the take's own typical energy, so
// the same numbers transfer between takes, frame rates, marker sets and capture systems.
enum class EnergyScale {
  kMean,    // E · level / mean(E)  (the default: see scale_level)
  kMedian,  // E · level / median(E)
  kNone,    // the raw curve (m/s), for curves already in the units the thresholds were chosen for
};

// Defaults are the method's global ones (Table C.6, Aizu-bandaisan), from shared/defaults.json: Th_Pr = 2.5,
// Diff_Ht = 4.8; distance 25 and interval 50 frames at the method's 120 fps, here in seconds. Use
// local_candidate_options() for the local curve.
struct CandidateOptions {
  // Th_Pr: a local minimum at or below this is a candidate
  double prime_threshold = shared_defaults().global.prime;
  // Diff_Ht: else its rise to the neighbouring maxima must reach this
  double height_threshold = shared_defaults().global.height;
  // Diff_Dt: the minimum is searched within ± this of the beat
  double distance_s = shared_defaults().global.distance_s;
  // Diff_In: consecutive candidates at least this far apart
  double interval_s = shared_defaults().global.interval_s;
  EnergyScale scale = EnergyScale::kMean;
  // Decision: the curve is scaled to a mean of 10, so Th_Pr^G = 2.5 means "a quarter of the take's mean
  // energy" and Diff_Ht^G = 4.8 "a rise of half the mean". Under this scale the method's four numbers
  // separate every hold of the demo from its off-beat motion over a wide range (sweep in
  // test_keyposes_on_demo); the mean beat the median and levels 5 and 20 on ChoreoNet (80 Hz Vicon;
  // test_keyposes_on_choreonet).
  double scale_level = 10;
  // The rise is measured to the highest energy reached on each side before the curve falls below the minimum
  // again (its prominence), looking at most this far; the smaller side counts, so a candidate is a valley.
  double height_span_s = 1.0;
  // A curve whose typical energy is below this (in the curve's own units, m/s) is motionless: it is scaled as
  // if its typical energy were this, so that rounding noise is not blown up into minima and maxima.
  double still_below = 1e-3;
};

// The method's local-curve thresholds (shared/defaults.json): Th_Pr^L = 1.5, Diff_Ht^L = 5.4.
CandidateOptions local_candidate_options();

struct Candidate {
  int frame = 0;
  int beat = 0;           // index of the beat it was found for
  double energy = 0;      // the scaled energy at the frame
  double rise = 0;        // the scaled rise to the neighbouring maxima (prominence)
  bool by_prime = false;  // accepted by Th_Pr (else by Diff_Ht)
};

// The divisor that makes the curve scale-free: scaled = energy / energy_unit(energy, options).
double energy_unit(const std::vector<double>& energy, const CandidateOptions& options);

// energy: #frames at fps (frame t at t / fps s); beats_s: increasing beat times. For each beat, the lowest
// local minimum of the energy within distance_s of the beat (and at least interval_s after the previous
// candidate) becomes a candidate if its scaled energy ≤ prime_threshold, or else if its rise ≥
// height_threshold. Returns candidates in frame order, at most one per beat. kInvalidArgument for bad options
// or fps.
Result<std::vector<Candidate>> find_candidates(const std::vector<double>& energy, double fps,
                                               const std::vector<double>& beats_s,
                                               const CandidateOptions& options = {});

}  // namespace keypose
