// Keyposes from the global and local candidates (Algorithm 3), and the whole keypose stage in one call: the
// energy method (the method's reference), or the beat-aligned optimal selection (optimal_keyposes.h) beside
// the energy curves and candidates.
#pragma once

#include "core/defaults/shared_defaults.h"

#include <vector>

#include "core/keypose/compute_energy.h"
#include "core/keypose/find_candidates.h"
#include "core/keypose/optimal_keyposes.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

// Which method (and which curve) made a keypose: the energy method's global or local candidate, the speed
// baseline, the optimal selection.
enum class KeyposeSource { kGlobal, kLocal, kSpeed, kOptimal };
const char* keypose_source_name(KeyposeSource source);  // "global", "local", "speed", "optimal"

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

enum class KeyposeMethod {
  kEnergy,   // Algorithm 3 on the energy candidates (the method)
  kOptimal,  // optimal_keyposes: the K near-beat poses that rebuild the motion best
};
const char* keypose_method_name(KeyposeMethod method);  // "energy", "optimal"

struct KeyposeOptions {
  EnergyOptions energy;
  CandidateOptions global;                             // Th_Pr^G 2.5, Diff_Ht^G 4.8
  CandidateOptions local = local_candidate_options();  // Th_Pr^L 1.5, Diff_Ht^L 5.4
  // Energy keyposes without motion between them are one (merge_still_keyposes): RMS marker distance, m.
  // Measured on the demo (test_keyposes_on_demo, StillPosesAreOneKeypose): the ready pose stays within
  // 2 mm RMS at 1 mm marker noise and within 6 mm at 3 mm, while consecutive danced keyposes are at least
  // 10 cm RMS apart; 3 cm leaves room for a real hold's sway. 0 keeps every keypose.
  double still_m = shared_defaults().still_m;
  KeyposeMethod method = shared_defaults().optimal_method ? KeyposeMethod::kOptimal : KeyposeMethod::kEnergy;
  // For kOptimal. count 0 and budget_mm 0: as many keyposes as the energy method finds (at least one). Its
  // distance_s is replaced by global.distance_s, so one Diff_Dt bounds both methods.
  OptimalKeyposeOptions optimal;
};

struct KeyposeExtraction {
  EnergyCurves energy;     // in m/s (see compute_energy.h); the thresholds apply to energy / energy_unit(...)
  double global_unit = 1;  // energy_unit of each curve
  double local_unit = 1;
  std::vector<Candidate> global_candidates;
  std::vector<Candidate> local_candidates;
  std::vector<Keypose> keyposes;
  KeyposeMethod method = KeyposeMethod::kEnergy;  // the method that made `keyposes`
  int energy_keypose_count = 0;                   // what the energy method found (= keyposes.size() for it)
  double optimal_rms_mm = 0;                      // kOptimal: the selection's RMS rebuild error
};

// compute_energy → find_candidates on each curve → select_keyposes → merge_still_keyposes; with
// options.method kOptimal the keyposes are then optimal_keyposes' (source kOptimal, the energy curves and
// candidates kept for display). beats.times_s in seconds from the first frame. Errors from the stages (bad
// motion shape, bad options) are passed on.
Result<KeyposeExtraction> extract_keyposes(const BodyMotion& motion, const BeatGrid& beats,
                                           const KeyposeOptions& options = {});

}  // namespace keypose
