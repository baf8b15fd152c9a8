// One take's cycle rebuilt from both eigen prototypes of a comparison with each asked number of dimensions K'
// (dissertation eqs 3.8-3.9), and scored against the normalised cycle (Tables 3.2-3.3: end-effector and
// marker errors, link-length deviation). One projection per prototype at the largest K' asked; the
// dimensions are then added one at a time (add_dimension), so a sweep over K' costs one projection.
#pragma once

#include <vector>

#include "core/lowdim/compare_prototypes.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct CycleRebuild {
  std::vector<int> dims;           // as asked
  std::vector<DimsErrors> errors;  // [i]: with dims[i] components
  // [i]: the cycle (#cycle frames by 3·33) rebuilt with dims[i] components; empty unless frames were asked.
  std::vector<MatrixRX> keypose;
  std::vector<MatrixRX> uniform;
};

// comparison: from prepare_comparison (or compare_prototypes). take_index into comparison.takes; dims: each
// in 1..comparison.max_dims, in any order, repeats allowed. keep_frames false: the errors only.
// kInvalidArgument for a take index or a K' out of range, or no dims.
Result<CycleRebuild> rebuild_cycle(const PrototypeComparison& comparison, int take_index,
                                   const std::vector<int>& dims, bool keep_frames = true);

}  // namespace keypose
