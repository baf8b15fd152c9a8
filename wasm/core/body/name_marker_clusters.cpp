// The clusters named step by step from their layout (core/body/cluster_layout.h): head and feet, pelvis, the
// sides from the feet, thorax, then each side's legs and arms.
#include "core/body/name_marker_clusters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include "core/body/cluster_layout.h"
#include "core/body/foot_forward.h"

namespace keypose {

namespace {

// A cluster on the shoulder keeps its distance to the thorax within this (SD); one on the upper arm, turning
// about the shoulder, does not.
constexpr double kShoulderSpreadM = 0.015;
// The thorax's cluster lies within this of the pelvis's mid-plane (left to right); a shoulder's is farther.
constexpr double kMidlineM = 0.08;

using Vec = Eigen::Vector3d;

bool known(const Vec& v) {
  return v.allFinite();
}

// The groups found so far, by their part of the body.
struct Parts {
  int head = -1, foot_a = -1, foot_b = -1, pelvis = -1, thorax = -1;
  std::vector<char> taken;
  std::vector<double> side_sum;  // summed offset to the pelvis's right over the facing frames (+ right)
  int facing_frames = 0;
};

// The head is the highest group, the feet the two lowest.
std::optional<Error> find_head_and_feet(const ClusterLayout& layout, Parts& parts) {
  const int g = static_cast<int>(layout.groups.size());
  std::vector<int> order(g);
  for (int c = 0; c < g; ++c) order[c] = c;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return layout.level[a] > layout.level[b]; });
  parts.head = order.front(), parts.foot_a = order[g - 1], parts.foot_b = order[g - 2];
  if (!(layout.level[parts.head] > 0.8))
    return make_error(ErrorCode::kNotEnoughData,
                      "no marker cluster at head height (the highest is at " +
                          std::to_string(static_cast<int>(100 * layout.level[parts.head])) +
                          " % of the body's height)");
  if (!(layout.level[parts.foot_a] < 0.25 && layout.level[parts.foot_b] < 0.25))
    return make_error(ErrorCode::kNotEnoughData, "no two marker clusters at the feet");
  parts.taken.assign(g, 0);
  parts.taken[parts.head] = parts.taken[parts.foot_a] = parts.taken[parts.foot_b] = 1;
  return std::nullopt;
}

// The pelvis moves with the head and stays as far from one foot as from the other (a thigh or a hand is
// nearer one of them).
std::optional<Error> find_pelvis(const ClusterLayout& layout, Parts& parts) {
  double pelvis_score = std::numeric_limits<double>::infinity();
  for (int c = 0; c < static_cast<int>(layout.groups.size()); ++c) {
    if (parts.taken[c] || !(layout.level[c] > 0.35 && layout.level[c] < 0.75)) continue;
    const std::vector<double> to_a = layout.distances(c, parts.foot_a),
                              to_b = layout.distances(c, parts.foot_b);
    std::vector<double> uneven;
    for (std::size_t i = 0; i < std::min(to_a.size(), to_b.size()); ++i)
      uneven.push_back(std::abs(to_a[i] - to_b[i]));
    const double score = spread(layout.distances(c, parts.head)) + median_or_nan(uneven);
    if (score < pelvis_score) parts.pelvis = c, pelvis_score = score;
  }
  if (parts.pelvis < 0) return make_error(ErrorCode::kNotEnoughData, "no marker cluster at the pelvis");
  parts.taken[parts.pelvis] = 1;
  return std::nullopt;
}

// Front from the feet on the floor (foot_forward_from_heights: the ankle is the highest, the toe the farthest
// from it); each group's side across the front, summed over those frames.
std::optional<Error> find_sides(const Take& take, const ClusterLayout& layout, Parts& parts) {
  const int g = static_cast<int>(layout.groups.size());
  parts.side_sum.assign(g, 0.0);
  for (std::size_t f = 0; f < layout.frames.size(); ++f) {
    Vec forward = Vec::Zero();
    int feet = 0;
    for (int foot : {parts.foot_a, parts.foot_b}) {
      if (layout.groups[foot].size() < 2 || !known(layout.centre[foot][f]) ||
          (layout.centre[foot][f].z() - layout.floor) > 0.1 * layout.height)
        continue;
      std::vector<Vec> markers;
      for (int m : layout.groups[foot]) markers.push_back(layout.marker(take, f, m));
      const Vec along = foot_forward_from_heights(markers, Vec::UnitZ());
      if (along.norm() > 0.05) forward += along.normalized(), ++feet;
    }
    if (feet == 0 || forward.norm() < 0.5 * feet || !known(layout.centre[parts.pelvis][f])) continue;
    const Vec right = forward.normalized().cross(Vec::UnitZ());
    for (int c = 0; c < g; ++c)
      if (known(layout.centre[c][f]))
        parts.side_sum[c] += (layout.centre[c][f] - layout.centre[parts.pelvis][f]).dot(right);
    ++parts.facing_frames;
  }
  if (parts.facing_frames == 0)
    return make_error(ErrorCode::kNotEnoughData,
                      "no frame where the feet clusters stand on the floor and show the front");
  if ((parts.side_sum[parts.foot_a] > 0) == (parts.side_sum[parts.foot_b] > 0))
    return make_error(ErrorCode::kNotEnoughData,
                      "the two feet clusters are not on either side of the pelvis");
  return std::nullopt;
}

// The thorax: between pelvis and head and not off to a side (shoulder clusters, which move with the trunk
// nearly as well, are), the one moving with both the most. A body may have none.
void find_thorax(const ClusterLayout& layout, Parts& parts) {
  double best = std::numeric_limits<double>::infinity();
  for (int c = 0; c < static_cast<int>(layout.groups.size()); ++c) {
    if (parts.taken[c] ||
        !(layout.level[c] > layout.level[parts.pelvis] && layout.level[c] < layout.level[parts.head]))
      continue;
    if (!(std::abs(parts.side_sum[c]) / parts.facing_frames < kMidlineM)) continue;
    if (const double s = spread(layout.distances(c, parts.head)) + spread(layout.distances(c, parts.pelvis));
        s < best)
      best = s, parts.thorax = c;
  }
  if (parts.thorax >= 0) parts.taken[parts.thorax] = 1;
}

// One side's limbs: the groups on that side nearer its foot than the trunk are legs (thigh above shank), the
// others arms ordered from the trunk (shoulder, upper arm, forearm, hand).
void name_limbs(int side, const ClusterLayout& layout, const Parts& parts, std::vector<std::string>& names) {
  const int g = static_cast<int>(layout.groups.size());
  auto median_distance = [&](int c, auto&& to) {
    std::vector<double> d;
    for (std::size_t f = 0; f < layout.frames.size(); ++f) {
      const Vec target = to(f);
      if (known(layout.centre[c][f]) && known(target)) d.push_back((layout.centre[c][f] - target).norm());
    }
    return median_or_nan(d);
  };
  auto trunk_top = [&](std::size_t f) -> Vec {
    return parts.thorax >= 0 ? layout.centre[parts.thorax][f]
                             : Vec(0.5 * (layout.centre[parts.pelvis][f] + layout.centre[parts.head][f]));
  };
  const int own_foot = (parts.side_sum[parts.foot_a] > 0) == (side == 1) ? parts.foot_a : parts.foot_b;
  std::vector<std::pair<double, int>> legs, arms;
  for (int c = 0; c < g; ++c) {
    if (parts.taken[c] || (parts.side_sum[c] > 0) != (side == 1)) continue;
    const double to_foot = median_distance(c, [&](std::size_t f) { return layout.centre[own_foot][f]; });
    const double to_trunk = median_distance(c, trunk_top);
    if (to_foot < to_trunk)
      legs.emplace_back(-layout.level[c], c);
    else
      arms.emplace_back(to_trunk, c);
  }
  std::sort(legs.begin(), legs.end());
  std::sort(arms.begin(), arms.end());
  const std::string s = side == 1 ? "R" : "L";
  // A shoulder cluster (OptiTrack's LShoulder) keeps its distance to the trunk; an upper arm turns about it.
  if (arms.size() >= 2 &&
      spread(layout.distances(arms.front().second, parts.thorax >= 0 ? parts.thorax : parts.head)) <
          kShoulderSpreadM) {
    names[arms.front().second] = s + "SHOULDER";
    arms.erase(arms.begin());
  }
  if (legs.size() == 1)
    names[legs[0].second] = s + (layout.level[legs[0].second] > 0.33 ? "THIGH" : "SHANK");
  else if (legs.size() >= 2)
    names[legs.front().second] = s + "THIGH", names[legs.back().second] = s + "SHANK";
  if (arms.size() == 1)
    names[arms[0].second] = s + (arms[0].first < 0.22 * layout.height ? "UARM" : "HAND");
  else if (arms.size() >= 2)
    names[arms.front().second] = s + "UARM", names[arms.back().second] = s + "HAND";
  if (arms.size() >= 3) names[arms[1].second] = s + "FARM";
}

// The take with each named group's markers renamed <NAME>1, <NAME>2, ...
NamedClusters renamed(const Take& take, const ClusterLayout& layout, const std::vector<std::string>& names) {
  NamedClusters out;
  out.take = take;
  int named_markers = 0;
  for (std::size_t c = 0; c < layout.groups.size(); ++c) {
    if (names[c].empty()) continue;
    ++out.segments;
    for (std::size_t i = 0; i < layout.groups[c].size(); ++i)
      out.take.labels[layout.groups[c][i]] = names[c] + std::to_string(i + 1);
    named_markers += static_cast<int>(layout.groups[c].size());
  }
  out.unused = take.marker_count() - named_markers;
  out.note = "the markers are unlabelled: " + std::to_string(named_markers) + " of " +
             std::to_string(take.marker_count()) + " form " + std::to_string(out.segments) +
             " rigid clusters, named by their places on the body (a guess; confirm it in the mapping dialog)";
  return out;
}

}  // namespace

Result<NamedClusters> name_marker_clusters(const Take& take, const std::vector<std::vector<int>>& clusters) {
  auto layout = measure_cluster_layout(take, clusters);
  if (!layout) return layout.error();
  Parts parts;
  if (auto error = find_head_and_feet(*layout, parts)) return *error;
  if (auto error = find_pelvis(*layout, parts)) return *error;
  if (auto error = find_sides(take, *layout, parts)) return *error;
  find_thorax(*layout, parts);

  std::vector<std::string> names(layout->groups.size());
  names[parts.head] = "HEAD", names[parts.pelvis] = "PELVIS";
  if (parts.thorax >= 0) names[parts.thorax] = "THORAX";
  for (int foot : {parts.foot_a, parts.foot_b})
    names[foot] = std::string(parts.side_sum[foot] > 0 ? "R" : "L") + "FOOT";
  for (int side = 0; side < 2; ++side) name_limbs(side, *layout, parts, names);
  return renamed(take, *layout, names);
}

}  // namespace keypose
