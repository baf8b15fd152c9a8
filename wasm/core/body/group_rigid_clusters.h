// Unlabelled markers grouped into rigid clusters, one per body segment, as active-marker systems (PhoeniX,
// Codamotion, Visualeyez) and cluster marker sets place them: markers on one segment keep their distances
// while the body moves, markers on different segments do not. Complete linkage, closest pair first: two
// groups join when every pair of their markers keeps its distance within max_sd_m (standard deviation over
// the frames where both are seen) and lies within max_span_m (a segment's markers are close together).
// Kirk, O'Brien and Forsyth (2005), "Skeletal parameter estimation from optical motion capture data", group
// markers the same way before finding the joints.
#pragma once

#include <vector>

#include "core/types.h"

namespace keypose {

struct RigidClusterOptions {
  double max_sd_m = 0.015;   // noisy active markers keep 1–9 mm within a segment (Dance.c3d)
  double max_span_m = 0.35;  // wider than a segment's cluster, narrower than two segments'
  int max_frames = 2000;     // frames sampled evenly over the take (the distances' spread is stable)
};

// Each cluster: the take's marker indices, in index order; clusters ordered by their first marker. A marker
// that keeps its distance to no other is a cluster of its own.
std::vector<std::vector<int>> group_rigid_clusters(const Take& take, const RigidClusterOptions& options = {});

}  // namespace keypose
