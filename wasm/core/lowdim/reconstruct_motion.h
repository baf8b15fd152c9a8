// Low-dimensional motion (dissertation eqs 3.8-3.9, 3.11-3.12): every pose projected on the first K'
// components of an eigen prototype (the coefficients are the low-dimensional motion curve) and rebuilt from
// them.
#pragma once

#include <vector>

#include "core/lowdim/eigen_prototype.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct LowDimMotion {
  // #frames by K' (approach 1) or by 3·K' (approach 2: the K' x coefficients, then y, then z): Ψ of eq. 3.8.
  MatrixRX coefficients;
  MatrixRX
      rebuilt;  // #frames by 3N: the mean pose plus the components weighted by the coefficients (eq. 3.9)
};

// poses: #frames by 3N (normalised, as the prototype's poses). dims = K' in 1..prototype.max_dims().
// kInvalidArgument for a width that does not match the prototype or dims out of range.
Result<LowDimMotion> reconstruct_motion(const EigenPrototype& prototype, const MatrixRX& poses, int dims);

// The coefficients alone (the low-dimensional motion curve): #frames by K' (approach 2: 3·K').
Result<MatrixRX> project_motion(const EigenPrototype& prototype, const MatrixRX& poses, int dims);

// Rebuilds poses from coefficients alone (e.g. a curve edited in eigen space): coefficients #frames by the
// width reconstruct_motion returns for the same dims. Result #frames by 3N.
Result<MatrixRX> rebuild_from_coefficients(const EigenPrototype& prototype, const MatrixRX& coefficients,
                                           int dims);

// Adds the components of dimension `dim` (1-based; approach 2: that dimension of each axis) weighted by
// coefficients computed for max_dims >= dim to rebuilt, in place: starting from the mean pose and applying
// dim = 1..K' gives reconstruct_motion(..., K').rebuilt, so a sweep over K' costs one projection.
void add_dimension(const EigenPrototype& prototype, const MatrixRX& coefficients, int max_dims, int dim,
                   MatrixRX& rebuilt);

}  // namespace keypose
