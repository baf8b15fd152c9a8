// Keyposes from the global and local candidates (Algorithm 3), and the whole energy method in one call.
#pragma once

#include <vector>

#include "core/keypose/compute_energy.h"
#include "core/keypose/find_candidates.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

enum class KeyposeSource { kGlobal, kLocal, kSpeed };
const char* keypose_source_name(KeyposeSource source);  // "global", "local", "speed"

struct Keypose {
  int frame = 0;
  double time_s = 0;
  int beat = 0;  // index into the beat grid
  KeyposeSource source = KeyposeSource::kGlobal;
};

// Algorithm 3: per beat, the global candidate found for it if there is one, else the local candidate.
// Decision (the method does not say): a local candidate on a frame already taken by a keypose is dropped, so
// a pose is never extracted twice. Returns keyposes in beat order.
std::vector<Keypose> select_keyposes(const std::vector<Candidate>& global,
                                     const std::vector<Candidate>& local, double fps);

struct KeyposeOptions {
  EnergyOptions energy;
  CandidateOptions global;                             // Th_Pr^G 2.5, Diff_Ht^G 4.8
  CandidateOptions local = local_candidate_options();  // Th_Pr^L 1.5, Diff_Ht^L 5.4
};

struct KeyposeExtraction {
  EnergyCurves energy;     // in m/s (see compute_energy.h); the thresholds apply to energy / energy_unit(...)
  double global_unit = 1;  // energy_unit of each curve
  double local_unit = 1;
  std::vector<Candidate> global_candidates;
  std::vector<Candidate> local_candidates;
  std::vector<Keypose> keyposes;
};

// compute_energy → find_candidates on each curve → select_keyposes. beats.times_s in seconds from the first
// frame. Errors from the stages (bad motion shape, bad options) are passed on.
Result<KeyposeExtraction> extract_keyposes(const BodyMotion& motion, const BeatGrid& beats,
                                           const KeyposeOptions& options = {});

}  // namespace keypose
