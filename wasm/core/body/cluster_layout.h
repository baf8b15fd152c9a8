// Where rigid clusters of unlabelled markers are on a standing body, measured over sampled frames: the take
// stood up (Z as read when the reader knew the up axis, else the axis of the largest extent, pointing to
// where most markers are), each cluster's centre per frame, the floor, the body's height and each cluster's
// median height as a share of it. name_marker_clusters names the clusters from it.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct ClusterLayout {
  using Vec = Eigen::Vector3d;

  std::vector<std::vector<int>> groups;  // the clusters of two or more markers (marker indices)
  std::vector<Eigen::Index> frames;      // the sampled frames (at most 2000, evenly spread)
  Eigen::Matrix3d turn;                  // stands the take up (Z up)
  std::vector<std::vector<Vec>> centre;  // per group, per sampled frame; NaN where a marker is unseen
  double floor = 0;                      // median lowest marker height, metres
  double height = 0;                     // median highest marker height above the floor, metres
  std::vector<double> level;             // per group: median centre height above the floor / height

  // Marker m in sampled frame f, stood up.
  Vec marker(const Take& take, std::size_t f, int m) const;
  // The distance between two groups' centres in every sampled frame where both are seen.
  std::vector<double> distances(int a, int b) const;
};

// Errors: kNotEnoughData (fewer than 7 clusters of two or more; a height outside 1.0–2.5 m).
Result<ClusterLayout> measure_cluster_layout(const Take& take, const std::vector<std::vector<int>>& clusters);

// The median of v, NaN when v is empty (a cluster never seen whole).
double median_or_nan(std::vector<double> v);
// The standard deviation of v (infinite with fewer than two values).
double spread(const std::vector<double>& v);

}  // namespace keypose
