#include "core/body/cluster_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Geometry>

#include "core/body/largest_extent_axis.h"
#include "core/signal/median.h"

namespace keypose {

namespace {

using Vec = Eigen::Vector3d;

constexpr int kMaxFrames = 2000;  // frames sampled evenly: the layout's medians are stable

bool seen(const Take& take, Eigen::Index t, int m) {
  const bool have_valid = take.valid.rows() == take.positions.rows();
  return (!have_valid || take.valid(t, m)) && take.positions.block<1, 3>(t, 3 * m).allFinite();
}

// The turn that stands the take up: Z as read when the reader knew the up axis (Z far the largest extent),
// else the axis of the largest extent, pointing to where most markers are.
Eigen::Matrix3d up_turn(const Take& take, const std::vector<Eigen::Index>& frames) {
  const Eigen::Index axis = largest_extent_axis(take, frames);
  double sign = 1;
  if (axis != 2) {
    std::vector<double> values;
    for (Eigen::Index t : frames)
      for (int m = 0; m < take.marker_count(); ++m)
        if (seen(take, t, m)) values.push_back(take.positions(t, 3 * m + axis));
    if (!values.empty()) {
      const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
      sign = median_or_nan(values) >= 0.5 * (*lo + *hi) ? 1.0 : -1.0;
    }
  }
  return Eigen::Quaterniond::FromTwoVectors(sign * Vec::Unit(axis), Vec::UnitZ()).toRotationMatrix();
}

// Each group's centre per sampled frame: the mean of its markers where all are seen.
void measure_centres(const Take& take, ClusterLayout& layout) {
  const std::size_t nf = layout.frames.size();
  const Vec unseen = Vec::Constant(std::numeric_limits<double>::quiet_NaN());
  layout.centre.assign(layout.groups.size(), std::vector<Vec>(nf, unseen));
  for (std::size_t c = 0; c < layout.groups.size(); ++c)
    for (std::size_t f = 0; f < nf; ++f) {
      Vec sum = Vec::Zero();
      bool all = true;
      for (int m : layout.groups[c]) {
        if (!seen(take, layout.frames[f], m)) {
          all = false;
          break;
        }
        sum += layout.marker(take, f, m);
      }
      if (all) layout.centre[c][f] = sum / static_cast<double>(layout.groups[c].size());
    }
}

// The floor and height: medians of each frame's lowest and highest marker.
void measure_height(const Take& take, ClusterLayout& layout) {
  std::vector<double> lows, tops;
  for (std::size_t f = 0; f < layout.frames.size(); ++f) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int m = 0; m < take.marker_count(); ++m)
      if (seen(take, layout.frames[f], m))
        lo = std::min(lo, layout.marker(take, f, m).z()), hi = std::max(hi, layout.marker(take, f, m).z());
    if (hi >= lo) lows.push_back(lo), tops.push_back(hi);
  }
  layout.floor = median_or_nan(lows);
  layout.height = median_or_nan(tops) - layout.floor;
}

// Each group's median centre height above the floor, as a share of the height.
void measure_levels(ClusterLayout& layout) {
  layout.level.assign(layout.groups.size(), 0);
  for (std::size_t c = 0; c < layout.groups.size(); ++c) {
    std::vector<double> z;
    for (const Vec& p : layout.centre[c])
      if (p.allFinite()) z.push_back((p.z() - layout.floor) / layout.height);
    layout.level[c] = z.empty() ? std::numeric_limits<double>::quiet_NaN() : median_or_nan(z);
  }
}

}  // namespace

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

ClusterLayout::Vec ClusterLayout::marker(const Take& take, std::size_t f, int m) const {
  return turn * take.positions.block<1, 3>(frames[f], 3 * m).transpose().cast<double>();
}

std::vector<double> ClusterLayout::distances(int a, int b) const {
  std::vector<double> d;
  for (std::size_t f = 0; f < frames.size(); ++f)
    if (centre[a][f].allFinite() && centre[b][f].allFinite())
      d.push_back((centre[a][f] - centre[b][f]).norm());
  return d;
}

Result<ClusterLayout> measure_cluster_layout(const Take& take,
                                             const std::vector<std::vector<int>>& clusters) {
  ClusterLayout layout;
  const Eigen::Index all_frames = take.positions.rows();
  const Eigen::Index step = std::max<Eigen::Index>(1, all_frames / kMaxFrames);
  for (Eigen::Index t = 0; t < all_frames; t += step) layout.frames.push_back(t);
  layout.turn = up_turn(take, layout.frames);
  for (const auto& c : clusters)
    if (c.size() >= 2) layout.groups.push_back(c);
  const int g = static_cast<int>(layout.groups.size());
  if (g < 7)
    return make_error(ErrorCode::kNotEnoughData, "the markers form " + std::to_string(g) +
                                                     " rigid clusters of two or more, too few for a body "
                                                     "(head, trunk and four limbs)");
  measure_centres(take, layout);
  measure_height(take, layout);
  if (!(layout.height >= 1.0 && layout.height <= 2.5)) {
    char text[96];
    std::snprintf(text, sizeof text, "the markers stand %.2f m tall, not a standing body (1.0–2.5 m)",
                  layout.height);
    return make_error(ErrorCode::kNotEnoughData, text);
  }
  measure_levels(layout);
  return layout;
}

}  // namespace keypose
