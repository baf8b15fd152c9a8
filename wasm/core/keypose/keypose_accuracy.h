// Precision and recall of extracted keyposes against reference ones (eq 2.5–2.6), and the threshold sweep of
// figures 2.27–2.30.
#pragma once

#include <vector>

#include "core/keypose/compute_energy.h"
#include "core/keypose/extract_keyposes.h"
#include "core/result.h"

namespace keypose {

struct AccuracyScores {
  int reference_count = 0;  // "total correct keyposes (in textbook)"
  int extracted_count = 0;  // "total extracted poses"
  int matched = 0;          // "correct keyposes in extracted poses"
  double precision = 0;     // matched / extracted (0 when nothing was extracted)
  double recall = 0;        // matched / reference (0 when there is no reference)
  double f_measure = 0;
};

// Times in seconds (any order). One-to-one matching: each reference keypose matches at most one extracted
// pose within ± tolerance_s and vice versa; the matching is a maximum one (greedy over sorted times is
// optimal for equal windows on a line).
AccuracyScores keypose_accuracy(const std::vector<double>& reference_s,
                                const std::vector<double>& extracted_s, double tolerance_s);

// Two takes' scores as one: the counts summed, precision, recall and F from the summed counts (pooled, not
// averaged, as the method's Table 2.3 counts over all performers).
AccuracyScores pool_accuracy(const AccuracyScores& a, const AccuracyScores& b);

struct SweepOptions {
  // Every pair (prime, height) of the two lists is a row. The defaults reproduce figures 2.27–2.30: the prime
  // threshold varied at Diff_Ht^G = 4.8, and the height threshold varied at Th_Pr^G = 2.5
  // (shared/defaults.json).
  std::vector<double> primes = shared_defaults().sweep_primes;
  std::vector<double> heights = {shared_defaults().global.height};
  std::vector<double> heights_at_base_prime = shared_defaults().sweep_heights_at_base_prime;
  double tolerance_s = shared_defaults().sweep_tolerance_s;
};

struct SweepRow {
  double prime_threshold = 0;   // Th_Pr^G
  double height_threshold = 0;  // Diff_Ht^G
  AccuracyScores global_only;   // the global candidates alone (as in the figures)
  AccuracyScores combined;      // Algorithm 3 with the local candidates at base's thresholds
};

// energy: compute_energy's curves; beats_s: the beat times; reference_s: the true keypose times. Rows for
// primes × heights, then base.global.prime_threshold × heights_at_base_prime. Other thresholds from base.
Result<std::vector<SweepRow>> sweep_thresholds(const EnergyCurves& energy, const std::vector<double>& beats_s,
                                               const std::vector<double>& reference_s,
                                               const KeyposeOptions& base = {},
                                               const SweepOptions& sweep = {});

}  // namespace keypose
