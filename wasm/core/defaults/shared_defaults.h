// The defaults the core shares with the CLI and the web app, read from shared/defaults.json (embedded at
// build time): the options structs take their initial values from here, so a default is changed in one place.
#pragma once

#include <vector>

namespace keypose {

struct KeyposeThresholdDefaults {
  double prime = 0;       // Th_Pr
  double height = 0;      // Diff_Ht
  double distance_s = 0;  // Diff_Dt
  double interval_s = 0;  // Diff_In
};

struct SharedDefaults {
  KeyposeThresholdDefaults global, local;  // the method's thresholds for each energy curve
  bool mass_weights = false;               // "weights": "mass" (else "uniform")
  double still_m = 0;                      // still poses: consecutive keyposes within this RMS are one
  bool optimal_method = false;             // "method": "optimal" (else "energy")
  int optimal_count = 0;                   // K for the optimal method (0: by budget, or as many as energy)
  double optimal_budget_mm = 0;            // its RMS error budget, mm
  double min_bpm = 0, max_bpm = 0;         // the tempo search range
  double prior_bpm = 0, prior_octaves = 0;
  std::vector<double> sweep_primes, sweep_heights_at_base_prime;
  double sweep_tolerance_s = 0;
};

// Parsed once; shared/defaults.json is checked at build time by the tests, so a missing member aborts.
const SharedDefaults& shared_defaults();

}  // namespace keypose
