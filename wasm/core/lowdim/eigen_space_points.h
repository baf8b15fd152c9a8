// Poses as points of the eigen space the app draws (dissertation figures 3.2-3.4): eigen keyposes and a
// performer's eigen motion in the prototype's first three coordinates.
#pragma once

#include <array>
#include <string>

#include "core/lowdim/eigen_prototype.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

// poses: #poses by 3N (normalised, as the prototype's). Result: #poses by 3. Approach 1: the coefficients of
// the first three components. Approach 2 has three PCAs, one per axis, so its three coordinates are the first
// component of x, of y and of z (the choice the text leaves open: each axis's strongest direction). A
// coordinate the prototype lacks (fewer than three components) is 0. kInvalidArgument for a width that does
// not match the prototype.
Result<MatrixRX> eigen_space_points(const EigenPrototype& prototype, const MatrixRX& poses);

// The axis names of those three coordinates: {"c1", "c2", "c3"} or {"x1", "y1", "z1"}.
std::array<std::string, 3> eigen_space_axis_names(PrototypeApproach approach);

}  // namespace keypose
