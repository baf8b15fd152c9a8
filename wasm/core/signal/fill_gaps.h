// Fills invalid samples of each marker by linear interpolation between the nearest valid frames
// (held constant before the first and after the last valid frame).
#pragma once

#include "core/types.h"

namespace keypose {

struct FilledPositions {
  MatrixRXf positions;           // #frames by 3·#markers
  double filled_share = 0;       // filled samples / all samples
  std::vector<int> never_valid;  // markers with no valid sample at all (left as they were)
};

// positions: #frames by 3·#markers; valid: #frames by #markers (1 = measured).
// positions is taken by value: move it in and the gaps are filled in place (no second copy of the take).
// Floats, as a body motion's; the interpolation is computed in double and rounded once.
FilledPositions fill_gaps(MatrixRXf positions, const ValidityRX& valid);

}  // namespace keypose
