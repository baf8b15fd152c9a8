// Which way a foot points, from the markers of a foot cluster, two ways: from under the leg (the foot reaches
// forward from beneath it) or from the markers' heights (the ankle is the foot's highest point, at its heel
// end). Used to tell front from back (and so left from right) on markers that carry no names, and to place
// heel and toes on a foot cluster.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace keypose {

// From the marker nearest the leg's point (seen from above) to the one farthest from it. Horizontal
// (perpendicular to up, a unit vector), not normalised; zero with fewer than two markers. A leg cluster off
// the ankle (a thigh wand ahead of it) can turn it round: check it against another cue.
Eigen::Vector3d foot_forward(const std::vector<Eigen::Vector3d>& foot, const Eigen::Vector3d& leg,
                             const Eigen::Vector3d& up);

// From the highest marker to the one farthest from it (seen from above); horizontal, not normalised.
Eigen::Vector3d foot_forward_from_heights(const std::vector<Eigen::Vector3d>& foot,
                                          const Eigen::Vector3d& up);

}  // namespace keypose
