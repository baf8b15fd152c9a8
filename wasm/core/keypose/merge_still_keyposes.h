// Still poses are one keypose: consecutive keyposes with no motion between them (a held freeze, the ready
// pose standing on several beats) are one pose held, not several.
#pragma once

#include <vector>

#include "core/keypose/extract_keyposes.h"
#include "core/types.h"

namespace keypose {

// positions: #frames by 3·#markers, metres (a body motion's floats; distances in double); keyposes in frame
// order. "No motion" between frames a and b: every frame a..b stays within still_m of frame a's pose, as the
// RMS over markers of the distance (so one marker's jitter does not count as motion, a limb moving does: a
// hand moving 10 cm is 3.5 cm RMS of 33). A run of keyposes without motion between them keeps its first
// (where the pose is reached). A run the take starts or ends in (no motion between it and the first or last
// frame) is the pose the take stands in before or after the dance, not a stop between movements (and the
// take's ends anchor every rebuild anyway): it is dropped. still_m <= 0 keeps every keypose.
std::vector<Keypose> merge_still_keyposes(const MatrixRXf& positions, const std::vector<Keypose>& keyposes,
                                          double still_m);

}  // namespace keypose
