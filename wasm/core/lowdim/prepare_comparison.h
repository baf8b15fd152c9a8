// The first half of the low-dimensional motion experiment (dissertation 3.4): one cycle of each take found
// and normalised, the eigen prototype of the cycles' keyposes and the one of as many uniformly spaced poses,
// and their ρ (eq. 3.10). No cycle is rebuilt yet: rebuild_cycle rebuilds and scores one take, and
// compare_prototypes does it for every take and every K'.
#pragma once

#include <vector>

#include "core/lowdim/compare_prototypes.h"
#include "core/result.h"

namespace keypose {

// The comparison with every field but the errors: takes[i].by_dims and the *_total_mm sums are empty.
// max_dims is options.max_dims clipped to what both prototypes offer. Errors name the take;
// kNotEnoughData when a take's cycle cannot be found or holds no keypose.
Result<PrototypeComparison> prepare_comparison(const std::vector<LowDimTake>& takes,
                                               const LowDimOptions& options = {});

}  // namespace keypose
