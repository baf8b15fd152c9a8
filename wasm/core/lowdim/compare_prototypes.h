// The low-dimensional motion experiment of dissertation 3.4-3.5 over several takes: normalise one cycle of
// each, build an eigen prototype from the cycles' keyposes and one from as many uniformly spaced poses,
// rebuild every frame of the cycles with K' = 1..max_dims components of each, and compare (ρ curves,
// end-effector and marker errors, link-length deviation).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/lowdim/eigen_prototype.h"
#include "core/lowdim/find_cycle.h"
#include "core/lowdim/normalize_motion.h"
#include "core/lowdim/reconstruction_error.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct LowDimTake {
  std::string name;
  MatrixRX positions;               // #frames by 3·33, body-model order, metres, Z up
  std::vector<int> keypose_frames;  // increasing
  std::optional<CycleRange> cycle;  // a user-marked cycle; otherwise find_cycle picks one
  int excerpt_keyposes = 0;         // > 0 without a cycle: keypose_excerpt of this many keyposes instead
};

// Where a take's cycle came from: marked by the user, found by find_cycle, or (the take does not repeat, or
// was asked for one) the keypose_excerpt that stands for it.
enum class CycleSource { kMarked, kFound, kExcerpt };

struct LowDimOptions {
  PrototypeApproach approach = PrototypeApproach::kJoint;
  int max_dims = 6;     // K' = 1..max_dims (clipped to what both prototypes offer)
  int cycle_index = 0;  // which of find_cycle's complete cycles each take contributes
  // Offset of the uniform grid as a share of its interval (see uniform_frames_in_cycle: 0 would sample the
  // demo's keyposes themselves).
  double uniform_phase = 0.5;
  NormalizeOptions normalize;  // applied to each cycle as one segment
  CycleOptions cycle;
  // The one rule for a take whose keyposes do not repeat (find_cycle refuses it): its keypose_excerpt of this
  // many keyposes stands for it, in the Eigen motion view, Learn, the exhibit and the study alike (a trial
  // should stay short: the demo's cycles have 8 keyposes). 0: refuse, as find_cycle does.
  int excerpt_without_cycle = 5;
};

struct DimsErrors {  // one take rebuilt with K' components
  ReconstructionError keypose;
  ReconstructionError uniform;
  double keypose_link_deviation = 0;  // mean |link_length_deviation| over frames and links
  double uniform_link_deviation = 0;
};

struct TakeComparison {
  std::string name;
  CycleRange cycle;
  int cycle_period = 0;  // keyposes per cycle as find_cycle found it (0 for a user-marked cycle)
  double cycle_score = 0;
  CycleSource cycle_source = CycleSource::kFound;
  std::vector<int> keypose_frames;  // the cycle's keyposes (take frames)
  std::vector<int> uniform_frames;  // as many uniformly spaced frames
  MatrixRX normalized;              // the cycle normalised: cycle.frame_count() by 3·33
  std::vector<DimsErrors> by_dims;  // [K' - 1]
};

struct PrototypeComparison {
  PrototypeApproach approach = PrototypeApproach::kJoint;
  int max_dims = 0;
  EigenPrototype keypose_prototype;
  EigenPrototype uniform_prototype;
  std::vector<double> rho_keypose;  // [K' - 1], eq. 3.10
  std::vector<double> rho_uniform;
  std::vector<TakeComparison> takes;
  std::vector<double> keypose_total_mm;  // [K' - 1]: end-effector error accumulated over all takes
  std::vector<double> uniform_total_mm;
};

// prepare_comparison, then rebuild_cycle on every take with K' = 1..max_dims for the errors (no rebuilt
// frames are kept). Errors name the take. kNotEnoughData when a take's cycle cannot be found or holds no
// keypose.
Result<PrototypeComparison> compare_prototypes(const std::vector<LowDimTake>& takes,
                                               const LowDimOptions& options = {});

}  // namespace keypose
