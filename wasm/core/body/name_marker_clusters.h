// Rigid clusters of unlabelled markers (group_rigid_clusters) named by the body segment each is on, so that
// landmarks_from_marker_clusters can place the body markers from them. The labels become HEAD1…, THORAX1…,
// PELVIS1…, and per side (L/R) SHOULDER1…, UARM1…, FARM1…, HAND1…, THIGH1…, SHANK1…, FOOT1… (LTHIGH2,
// RFOOT1).
//
// By the body's layout, in a take turned so that its up is Z (a file that does not say which axis is up
// stands along its markers' largest extent, the way most markers are above the middle: the upper body
// carries more of them):
//   head      the cluster highest over the take (median), above 0.8 of the body's height
//   feet      the two lowest, below a quarter of the height
//   pelvis    between 0.35 and 0.75 of the height, the one whose distance to the head varies least (the
//             trunk moves as one; arms do not)
//   thorax    between pelvis and head and within 8 cm of the pelvis's mid-plane, varying least against both
//   sides     left or right of the pelvis across the feet's direction (a foot's highest marker is at its
//             ankle, its farthest one at the toe), over the frames where the feet stand on the floor
//   legs      the clusters nearer the feet than the thorax, thigh above shank
//   arms      the others, upper arm nearest the thorax, then forearm, then hand; the nearest is a shoulder
//             cluster when its distance to the thorax keeps within 15 mm
// Markers in no cluster of two or more, and clusters beyond a segment's count, keep their labels (unused).
#pragma once

#include <string>
#include <vector>

#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct NamedClusters {
  Take take;         // the take with its clustered markers renamed (positions shared in value)
  int segments = 0;  // clusters named
  int unused = 0;    // markers left with their labels
  std::string note;  // one sentence for the mapping report
};

// Errors: kNotEnoughData naming what the layout lacks (fewer than 7 clusters, a height outside 1.0–2.5 m, no
// head or feet cluster, no pelvis, no frame where the feet tell the front).
Result<NamedClusters> name_marker_clusters(const Take& take, const std::vector<std::vector<int>>& clusters);

}  // namespace keypose
