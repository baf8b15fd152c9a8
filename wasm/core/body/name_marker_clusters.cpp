#include "core/body/name_marker_clusters.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Geometry>

#include "core/body/foot_forward.h"
#include "core/body/largest_extent_axis.h"
#include "core/signal/median.h"

namespace keypose {

namespace {

constexpr int kMaxFrames = 2000;  // frames sampled evenly: the layout's medians are stable
// A cluster on the shoulder keeps its distance to the thorax within this (SD); one on the upper arm, turning
// about the shoulder, does not.
constexpr double kShoulderSpreadM = 0.015;
// The thorax's cluster lies within this of the pelvis's mid-plane (left to right); a shoulder's is farther.
constexpr double kMidlineM = 0.08;

using Vec = Eigen::Vector3d;

// NaN when there is nothing to take the median of (a cluster never seen whole).
double median_or_nan(std::vector<double> v) {
  return median(std::move(v), std::numeric_limits<double>::quiet_NaN());
}

double spread(const std::vector<double>& v) {
  if (v.size() < 2) return std::numeric_limits<double>::infinity();
  double sum = 0, sum2 = 0;
  for (double x : v) sum += x, sum2 += x * x;
  const double m = sum / static_cast<double>(v.size());
  return std::sqrt(std::max(0.0, sum2 / static_cast<double>(v.size()) - m * m));
}

// The turn that stands the take up: Z as read when the reader knew the up axis (Z far the largest extent),
// else the axis of the largest extent, pointing to where most markers are.
Eigen::Matrix3d up_turn(const Take& take, const std::vector<Eigen::Index>& frames) {
  const Eigen::Index axis = largest_extent_axis(take, frames);
  const bool have_valid = take.valid.rows() == take.positions.rows();
  double sign = 1;
  if (axis != 2) {
    std::vector<double> values;
    for (Eigen::Index t : frames)
      for (int m = 0; m < take.marker_count(); ++m)
        if ((!have_valid || take.valid(t, m)) && take.positions.block<1, 3>(t, 3 * m).allFinite())
          values.push_back(take.positions(t, 3 * m + axis));
    if (!values.empty()) {
      const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
      sign = median_or_nan(values) >= 0.5 * (*lo + *hi) ? 1.0 : -1.0;
    }
  }
  return Eigen::Quaterniond::FromTwoVectors(sign * Vec::Unit(axis), Vec::UnitZ()).toRotationMatrix();
}

}  // namespace

Result<NamedClusters> name_marker_clusters(const Take& take, const std::vector<std::vector<int>>& clusters) {
  const Eigen::Index all_frames = take.positions.rows();
  const bool have_valid = take.valid.rows() == all_frames;
  std::vector<Eigen::Index> frames;
  const Eigen::Index step = std::max<Eigen::Index>(1, all_frames / kMaxFrames);
  for (Eigen::Index t = 0; t < all_frames; t += step) frames.push_back(t);
  const Eigen::Matrix3d turn = up_turn(take, frames);
  auto at = [&](Eigen::Index t, int m) -> Vec {
    return turn * take.positions.block<1, 3>(t, 3 * m).transpose().cast<double>();
  };
  auto seen = [&](Eigen::Index t, int m) {
    return (!have_valid || take.valid(t, m)) && take.positions.block<1, 3>(t, 3 * m).allFinite();
  };

  // The clusters of two or more markers, with their centres per sampled frame (NaN where one is unseen).
  std::vector<std::vector<int>> groups;
  for (const auto& c : clusters)
    if (c.size() >= 2) groups.push_back(c);
  const int g = static_cast<int>(groups.size());
  if (g < 7)
    return make_error(ErrorCode::kNotEnoughData, "the markers form " + std::to_string(g) +
                                                     " rigid clusters of two or more, too few for a body "
                                                     "(head, trunk and four limbs)");
  const std::size_t nf = frames.size();
  const Vec unseen = Vec::Constant(std::numeric_limits<double>::quiet_NaN());
  std::vector<std::vector<Vec>> centre(g, std::vector<Vec>(nf, unseen));
  for (int c = 0; c < g; ++c)
    for (std::size_t f = 0; f < nf; ++f) {
      Vec sum = Vec::Zero();
      bool all = true;
      for (int m : groups[c]) {
        if (!seen(frames[f], m)) {
          all = false;
          break;
        }
        sum += at(frames[f], m);
      }
      if (all) centre[c][f] = sum / static_cast<double>(groups[c].size());
    }
  auto known = [](const Vec& v) { return v.allFinite(); };

  // Floor, height and each cluster's median height above the floor.
  std::vector<double> lows, tops;
  for (std::size_t f = 0; f < nf; ++f) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int m = 0; m < take.marker_count(); ++m)
      if (seen(frames[f], m))
        lo = std::min(lo, at(frames[f], m).z()), hi = std::max(hi, at(frames[f], m).z());
    if (hi >= lo) lows.push_back(lo), tops.push_back(hi);
  }
  const double floor = median_or_nan(lows), height = median_or_nan(tops) - floor;
  if (!(height >= 1.0 && height <= 2.5)) {
    char text[96];
    std::snprintf(text, sizeof text, "the markers stand %.2f m tall, not a standing body (1.0–2.5 m)",
                  height);
    return make_error(ErrorCode::kNotEnoughData, text);
  }
  std::vector<double> level(g);
  for (int c = 0; c < g; ++c) {
    std::vector<double> z;
    for (const Vec& p : centre[c])
      if (known(p)) z.push_back((p.z() - floor) / height);
    level[c] = z.empty() ? std::numeric_limits<double>::quiet_NaN() : median_or_nan(z);
  }
  auto distances = [&](int a, int b) {
    std::vector<double> d;
    for (std::size_t f = 0; f < nf; ++f)
      if (known(centre[a][f]) && known(centre[b][f])) d.push_back((centre[a][f] - centre[b][f]).norm());
    return d;
  };

  std::vector<int> order(g);
  for (int c = 0; c < g; ++c) order[c] = c;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return level[a] > level[b]; });
  const int head = order.front(), foot_a = order[g - 1], foot_b = order[g - 2];
  if (!(level[head] > 0.8))
    return make_error(ErrorCode::kNotEnoughData, "no marker cluster at head height (the highest is at " +
                                                     std::to_string(static_cast<int>(100 * level[head])) +
                                                     " % of the body's height)");
  if (!(level[foot_a] < 0.25 && level[foot_b] < 0.25))
    return make_error(ErrorCode::kNotEnoughData, "no two marker clusters at the feet");
  std::vector<char> taken(g, 0);
  taken[head] = taken[foot_a] = taken[foot_b] = 1;

  // The pelvis moves with the head and stays as far from one foot as from the other (a thigh or a hand is
  // nearer one of them).
  int pelvis = -1;
  double pelvis_score = std::numeric_limits<double>::infinity();
  for (int c = 0; c < g; ++c) {
    if (taken[c] || !(level[c] > 0.35 && level[c] < 0.75)) continue;
    const std::vector<double> to_a = distances(c, foot_a), to_b = distances(c, foot_b);
    std::vector<double> uneven;
    for (std::size_t i = 0; i < std::min(to_a.size(), to_b.size()); ++i)
      uneven.push_back(std::abs(to_a[i] - to_b[i]));
    const double score = spread(distances(c, head)) + median_or_nan(uneven);
    if (score < pelvis_score) pelvis = c, pelvis_score = score;
  }
  if (pelvis < 0) return make_error(ErrorCode::kNotEnoughData, "no marker cluster at the pelvis");
  taken[pelvis] = 1;

  // Front from the feet on the floor (foot_forward_from_heights: the ankle is the highest, the toe the
  // farthest from it); sides across the front.
  std::vector<double> side_sum(g, 0.0);
  int facing_frames = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    Vec forward = Vec::Zero();
    int feet = 0;
    for (int k = 0; k < 2; ++k) {
      const int foot = k == 0 ? foot_a : foot_b;
      if (groups[foot].size() < 2 || !known(centre[foot][f]) || (centre[foot][f].z() - floor) > 0.1 * height)
        continue;
      std::vector<Vec> markers;
      for (int m : groups[foot]) markers.push_back(at(frames[f], m));
      const Vec along = foot_forward_from_heights(markers, Vec::UnitZ());
      if (along.norm() > 0.05) forward += along.normalized(), ++feet;
    }
    if (feet == 0 || forward.norm() < 0.5 * feet || !known(centre[pelvis][f])) continue;
    const Vec right = forward.normalized().cross(Vec::UnitZ());
    for (int c = 0; c < g; ++c)
      if (known(centre[c][f])) side_sum[c] += (centre[c][f] - centre[pelvis][f]).dot(right);
    ++facing_frames;
  }
  if (facing_frames == 0)
    return make_error(ErrorCode::kNotEnoughData,
                      "no frame where the feet clusters stand on the floor and show the front");
  if ((side_sum[foot_a] > 0) == (side_sum[foot_b] > 0))
    return make_error(ErrorCode::kNotEnoughData,
                      "the two feet clusters are not on either side of the pelvis");

  // The thorax: between pelvis and head and not off to a side (shoulder clusters, which move with the trunk
  // nearly as well, are), the one moving with both the most.
  int thorax = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int c = 0; c < g; ++c) {
    if (taken[c] || !(level[c] > level[pelvis] && level[c] < level[head])) continue;
    if (!(std::abs(side_sum[c]) / facing_frames < kMidlineM)) continue;
    if (const double s = spread(distances(c, head)) + spread(distances(c, pelvis)); s < best)
      best = s, thorax = c;
  }
  if (thorax >= 0) taken[thorax] = 1;

  // Limbs: nearer the feet than the thorax are legs; ordered along the limb from the trunk.
  std::vector<std::string> names(g);
  names[head] = "HEAD", names[pelvis] = "PELVIS";
  if (thorax >= 0) names[thorax] = "THORAX";
  const char* side_letter[2] = {"L", "R"};
  for (int foot : {foot_a, foot_b}) names[foot] = std::string(side_letter[side_sum[foot] > 0]) + "FOOT";
  auto median_distance = [&](int c, auto&& to) {
    std::vector<double> d;
    for (std::size_t f = 0; f < nf; ++f) {
      const Vec target = to(f);
      if (known(centre[c][f]) && known(target)) d.push_back((centre[c][f] - target).norm());
    }
    return median_or_nan(d);
  };
  auto trunk_top = [&](std::size_t f) -> Vec {
    return thorax >= 0 ? centre[thorax][f] : Vec(0.5 * (centre[pelvis][f] + centre[head][f]));
  };
  for (int side = 0; side < 2; ++side) {
    const int own_foot = (side_sum[foot_a] > 0) == (side == 1) ? foot_a : foot_b;
    std::vector<std::pair<double, int>> legs, arms;
    for (int c = 0; c < g; ++c) {
      if (taken[c] || (side_sum[c] > 0) != (side == 1)) continue;
      const double to_foot = median_distance(c, [&](std::size_t f) { return centre[own_foot][f]; });
      const double to_trunk = median_distance(c, trunk_top);
      if (to_foot < to_trunk)
        legs.emplace_back(-level[c], c);
      else
        arms.emplace_back(to_trunk, c);
    }
    std::sort(legs.begin(), legs.end());
    std::sort(arms.begin(), arms.end());
    const std::string s = side_letter[side];
    // A shoulder cluster (OptiTrack's LShoulder) keeps its distance to the trunk; an upper arm turns about
    // it.
    if (arms.size() >= 2 &&
        spread(distances(arms.front().second, thorax >= 0 ? thorax : head)) < kShoulderSpreadM) {
      names[arms.front().second] = s + "SHOULDER";
      arms.erase(arms.begin());
    }
    if (legs.size() == 1)
      names[legs[0].second] = s + (level[legs[0].second] > 0.33 ? "THIGH" : "SHANK");
    else if (legs.size() >= 2)
      names[legs.front().second] = s + "THIGH", names[legs.back().second] = s + "SHANK";
    if (arms.size() == 1)
      names[arms[0].second] = s + (arms[0].first < 0.22 * height ? "UARM" : "HAND");
    else if (arms.size() >= 2)
      names[arms.front().second] = s + "UARM", names[arms.back().second] = s + "HAND";
    if (arms.size() >= 3) names[arms[1].second] = s + "FARM";
  }

  NamedClusters out;
  out.take = take;
  int named_markers = 0;
  for (int c = 0; c < g; ++c) {
    if (names[c].empty()) continue;
    ++out.segments;
    for (std::size_t i = 0; i < groups[c].size(); ++i)
      out.take.labels[groups[c][i]] = names[c] + std::to_string(i + 1);
    named_markers += static_cast<int>(groups[c].size());
  }
  out.unused = take.marker_count() - named_markers;
  out.note = "the markers are unlabelled: " + std::to_string(named_markers) + " of " +
             std::to_string(take.marker_count()) + " form " + std::to_string(out.segments) +
             " rigid clusters, named by their places on the body (a guess; confirm it in the mapping dialog)";
  return out;
}

}  // namespace keypose
