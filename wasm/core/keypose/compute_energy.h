// The method's energy flow per frame (eq 2.3–2.4): how much the whole body moves, in the global (capture)
// coordinate system and in the body-centred one (where the whole-body translation and turning are removed).
#pragma once

#include <vector>

#include "core/defaults/shared_defaults.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

enum class EnergyWeights {
  kUniform,  // w_i = 1 for every marker: the method's choice (section 2.3.5)
  kMass,     // w_i = the marker's mass weight (Table 2.2 as read, body_model())
};

enum class EnergyFormula {
  // ‖Σ_i w_i V_i‖ as printed in eq 2.3: the norm of the (momentum-like) sum. Opposite limb motions cancel,
  // so it mostly follows the centre of mass.
  kNormOfSum,
  // Σ_i w_i ‖V_i‖: every marker's speed counts. The default (a decision; the method prints the norm of the
  // sum): a keypose is where every part stops, not only where the momentum cancels. Measured on the demo's 8
  // performers (test_keyposes_on_demo, FormulaAndWeightChoices): at 1 mm marker noise both find all 264
  // keyposes, but the sum of norms places them closer to the truth (mean offset 15 vs 24 ms); at 3 mm it
  // still
  // finds all (F 1.00 vs 0.99, offsets 19 vs 28 ms). Uniform weights do at least as well as the mass weights
  // (better at 3 mm), as the method reports (2.3.5). On ChoreoNet's figure boundaries, which are not holds,
  // every variant stays near chance precision (test_keyposes_on_choreonet).
  kSumOfNorms,
};

struct EnergyOptions {
  EnergyWeights weights = shared_defaults().mass_weights ? EnergyWeights::kMass : EnergyWeights::kUniform;
  EnergyFormula formula = EnergyFormula::kSumOfNorms;
  // Gaussian low-pass of the energy curves, sigma in seconds (0 = off). A held pose is a flat stretch of
  // marker noise; without it the lowest noise dip, anywhere in the hold, would be the candidate. The default
  // centres the candidate in the hold (measured on the demo: see test_keyposes_on_demo.cpp).
  double smooth_sigma_s = 0.07;
};

// The energy per frame in m/s (weighted), velocities by central differences (one-sided at the ends), then
// smoothed by options.smooth_sigma_s.
struct EnergyCurves {
  std::vector<double> global;  // #frames, F_t^G
  std::vector<double> local;   // #frames, F_t^L: velocities of the body-frame coordinates (body_frame.h)
  double fps = 0;
};

// motion.positions: #frames by 3·33 in body-model order, metres. kEmptyInput for fewer than 2 frames,
// kInvalidArgument for a bad shape, frame rate or
// smoothing.
Result<EnergyCurves> compute_energy(const BodyMotion& motion, const EnergyOptions& options = {});

}  // namespace keypose
