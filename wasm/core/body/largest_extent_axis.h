// Which axis of a take stands up when its file may not say (a PhoeniX C3D): Z, as the readers turn a file
// that says, unless another axis's extent over the markers is clearly larger (Z's under 1.2 times it), then
// the axis of the largest extent. Medians over `frames` of each frame's span of the markers seen.
#pragma once

#include <vector>

#include "core/types.h"

namespace keypose {

Eigen::Index largest_extent_axis(const Take& take, const std::vector<Eigen::Index>& frames);

}  // namespace keypose
