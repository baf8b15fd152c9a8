#include "core/body/label_markers_by_geometry.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Geometry>

#include "core/body/assign_by_least_cost.h"
#include "core/body/body_model.h"
#include "core/body/largest_extent_axis.h"
#include "core/signal/median.h"

namespace keypose {

namespace {

constexpr int kMinMarkers = 20;
constexpr int kVotingFrames = 60;
constexpr double kMissCost =
    0.3 * 0.3;  // m²: leaving a body marker unmatched costs as much as 30 cm (best of 15–60 cm measured)

struct FrameFit {
  std::vector<int> marker;  // per body marker, -1 unmatched
  double cost = 0;
  double yaw = 0;                                    // the turn about the vertical
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // through this point
};

bool is_arm(int b) {
  const std::string& name = body_model().markers[b].name;
  for (const char* part : {"ELB", "WRA", "WRB", "FIN"})
    if (name.size() == 4 && name.substr(1) == part) return true;
  return false;
}

// The trunk, head and legs (the body markers whose place a dance moves least) of one frame's observed markers
// (3 by #seen, stood on the floor and scaled), turned by yaw about the vertical through `centre`, matched to
// the rest pose. Markers left over (arms, extra markers of larger sets) stay unmatched at no cost.
FrameFit fit_at(const Eigen::Matrix3Xd& seen, const Eigen::Vector2d& centre, double yaw,
                const Eigen::Matrix3Xd& rest, const std::vector<int>& core) {
  const int n = static_cast<int>(seen.cols());
  const int rows = static_cast<int>(core.size());
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(rows, n + rows, kMissCost);
  for (int i = 0; i < n; ++i) {
    const double x = seen(0, i) - centre.x(), y = seen(1, i) - centre.y();
    const Eigen::Vector3d q(c * x - s * y, s * x + c * y, seen(2, i));
    for (int r = 0; r < rows; ++r) cost(r, i) = (q - rest.col(core[r])).squaredNorm();
  }
  const std::vector<int> assigned = assign_by_least_cost(cost);
  FrameFit fit;
  fit.yaw = yaw, fit.centre = centre;
  fit.marker.assign(kBodyMarkerCount, -1);
  for (int r = 0; r < rows; ++r) {
    fit.cost += cost(r, assigned[r]);
    if (assigned[r] < n) fit.marker[core[r]] = assigned[r];
  }
  return fit;
}

// The arms, from the markers the trunk, head and legs left: each arm marker at its rest-pose distance from
// its own side's shoulder marker (an arm turns about the shoulder), and nearer to that shoulder than to the
// other one; where the reach does not tell (the two wrist markers), the nearer to the rest pose's place.
void fit_arms(const Eigen::Matrix3Xd& seen, const Eigen::Matrix3Xd& rest, FrameFit& fit) {
  const BodyModel& model = body_model();
  const int lsho = fit.marker[model.index_of("LSHO")], rsho = fit.marker[model.index_of("RSHO")];
  if (lsho < 0 || rsho < 0) return;
  const int n = static_cast<int>(seen.cols());
  std::vector<bool> taken(n, false);
  for (int m : fit.marker)
    if (m >= 0) taken[m] = true;
  std::vector<int> free, arms;
  for (int i = 0; i < n; ++i)
    if (!taken[i]) free.push_back(i);
  for (int b = 0; b < kBodyMarkerCount; ++b)
    if (is_arm(b)) arms.push_back(b);
  const int rows = static_cast<int>(arms.size()), cols = static_cast<int>(free.size());
  Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(rows, cols + rows, kMissCost);
  const double c = std::cos(fit.yaw), s = std::sin(fit.yaw);
  auto turned = [&](int i) {
    const double x = seen(0, i) - fit.centre.x(), y = seen(1, i) - fit.centre.y();
    return Eigen::Vector3d(c * x - s * y, s * x + c * y, seen(2, i));
  };
  for (int r = 0; r < rows; ++r) {
    const bool left = model.markers[arms[r]].name[0] == 'L';
    const int own = left ? lsho : rsho, other = left ? rsho : lsho;
    const double reach = (rest.col(arms[r]) - rest.col(model.index_of(left ? "LSHO" : "RSHO"))).norm();
    for (int k = 0; k < cols; ++k) {
      const double d_own = (seen.col(free[k]) - seen.col(own)).norm();
      const double d_other = (seen.col(free[k]) - seen.col(other)).norm();
      cost(r, k) = (d_own - reach) * (d_own - reach) + (d_own < d_other ? 0.0 : kMissCost) +
                   0.1 * (turned(free[k]) - rest.col(arms[r])).squaredNorm();
    }
  }
  const std::vector<int> assigned = assign_by_least_cost(cost);
  for (int r = 0; r < rows; ++r)
    if (assigned[r] < cols) fit.marker[arms[r]] = free[assigned[r]];
}

// Where the feet point (horizontal, not normalised; zero when no foot is on the floor): the ankles are the
// highest markers below ankle height (the second one at least 10 cm from the first), each of the other low
// markers belongs to the nearer ankle, and the one farthest from its ankle is that foot's toe. Toes ahead of
// heels tell front from back, which the rest pose's near symmetry under a half turn does not. (Feet stand
// closer side by side than they are long, so grouping the low markers by distance alone splits toes from
// heels rather than left from right.)
Eigen::Vector2d feet_direction(const Eigen::Matrix3Xd& seen) {
  std::vector<int> low;
  for (int i = 0; i < seen.cols(); ++i)
    if (seen(2, i) < 0.2) low.push_back(i);
  auto across = [&](int i, int j) { return (seen.col(i) - seen.col(j)).head<2>().norm(); };
  std::vector<int> ankles;
  for (int pass = 0; pass < 2; ++pass) {
    int best = -1;
    for (int i : low)
      if ((ankles.empty() || across(i, ankles[0]) > 0.1) && (best < 0 || seen(2, i) > seen(2, best)))
        best = i;
    if (best >= 0) ankles.push_back(best);
  }
  if (ankles.empty() || low.size() < 3) return Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();
  for (int a = 0; a < static_cast<int>(ankles.size()); ++a) {
    int toe = -1;
    for (int i : low) {
      if (i == ankles[0] || (ankles.size() > 1 && i == ankles[1])) continue;
      const bool mine = ankles.size() == 1 || across(i, ankles[a]) <= across(i, ankles[1 - a]);
      if (mine && (toe < 0 || across(i, ankles[a]) > across(toe, ankles[a]))) toe = i;
    }
    if (toe >= 0 && across(toe, ankles[a]) > 0.08)
      direction += (seen.col(toe) - seen.col(ankles[a])).head<2>().normalized();
  }
  return direction;
}

// The best turn of one frame: a coarse search over the whole circle, then finer about the best, then again
// about the matched waist markers' centre (arms and legs pull the markers' mean off the pelvis).
FrameFit fit_frame(const Eigen::Matrix3Xd& seen, const Eigen::Matrix3Xd& rest, const std::vector<int>& waist,
                   const std::vector<int>& core) {
  const double pi = std::acos(-1.0);
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  int near_waist = 0;
  for (int i = 0; i < seen.cols(); ++i)
    if (std::abs(seen(2, i) - 1.0) < 0.15) centre += seen.col(i).head<2>(), ++near_waist;
  centre = near_waist > 0 ? Eigen::Vector2d(centre / near_waist)
                          : Eigen::Vector2d(seen.topRows<2>().rowwise().mean());
  FrameFit best;
  double best_yaw = 0;
  best.cost = std::numeric_limits<double>::infinity();
  auto consider = [&](double yaw) {
    FrameFit f = fit_at(seen, centre, yaw, rest, core);
    if (f.cost < best.cost) best = std::move(f), best_yaw = yaw;
  };
  // Turned so that the feet point to the rest pose's front (+Y), give or take 60°; all round without feet.
  const Eigen::Vector2d feet = feet_direction(seen);
  if (feet.norm() > 0.5) {
    const double facing = pi / 2 - std::atan2(feet.y(), feet.x());
    for (int k = -4; k <= 4; ++k) consider(facing + k * pi / 12);
  } else {
    for (int k = 0; k < 24; ++k) consider(2 * pi * k / 24);
  }
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {  // recentre on the waist markers matched so far
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      int count = 0;
      for (int b : waist)
        if (best.marker[b] >= 0) mean += seen.col(best.marker[b]).head<2>(), ++count;
      if (count == 0) break;
      centre = mean / count;
      best.cost = std::numeric_limits<double>::infinity();
      consider(best_yaw);
    }
    const double around = best_yaw;
    for (double step : {-10.0, -5.0, -2.5, 2.5, 5.0, 10.0}) consider(around + step * pi / 180);
  }
  fit_arms(seen, rest, best);
  return best;
}

}  // namespace

Result<GeometricLabels> label_markers_by_geometry(const Take& take) {
  const BodyModel& model = body_model();
  const int n = take.marker_count();
  const Eigen::Index frames = take.positions.rows();
  if (n < kMinMarkers)
    return make_error(ErrorCode::kNotEnoughData, "too few markers to label by their places on the body (" +
                                                     std::to_string(n) + "; at least " +
                                                     std::to_string(kMinMarkers) + ")");
  auto seen_at = [&](Eigen::Index t, int m) {
    return (take.valid.rows() != frames || take.valid(t, m)) &&
           take.positions.block<1, 3>(t, 3 * m).allFinite();
  };
  // The frames with the most markers seen (at least 90 % of them), spread over the take.
  std::vector<int> seen_count(frames, 0);
  for (Eigen::Index t = 0; t < frames; ++t)
    for (int m = 0; m < n; ++m) seen_count[t] += seen_at(t, m);
  const int most = frames > 0 ? *std::max_element(seen_count.begin(), seen_count.end()) : 0;
  if (most < std::max(kMinMarkers, static_cast<int>(0.9 * n)))
    return make_error(ErrorCode::kNotEnoughData,
                      "no frame where most markers are seen, to label them by their places on the body");
  std::vector<Eigen::Index> candidates;
  for (Eigen::Index t = 0; t < frames; ++t)
    if (seen_count[t] == most) candidates.push_back(t);
  std::vector<Eigen::Index> chosen;
  const int count = std::min<int>(kVotingFrames, static_cast<int>(candidates.size()));
  for (int k = 0; k < count; ++k) chosen.push_back(candidates[(k * candidates.size()) / count]);

  Eigen::Matrix3Xd rest(3, kBodyMarkerCount);
  for (int b = 0; b < kBodyMarkerCount; ++b) rest.col(b) = model.markers[b].rest;
  std::vector<int> waist = model.center_markers, core;
  for (int b = 0; b < kBodyMarkerCount; ++b)
    if (!is_arm(b)) core.push_back(b);

  // The labelling with the take turned by `turn` (so that its up is Z): the frames' fits and their votes.
  // Returns the mean cost of the frames' fits through `mean_cost`.
  auto label_turned = [&](const Eigen::Matrix3d& turn, double* mean_cost) -> std::optional<GeometricLabels> {
    auto at = [&](Eigen::Index t, int m) -> Eigen::Vector3d {
      return turn * take.positions.block<1, 3>(t, 3 * m).transpose().cast<double>();
    };
    // Floor and height: the lowest marker over the chosen frames stands on the floor, the frames' median top
    // marker is the rest pose's top (the arms are mostly below the head).
    const double rest_top = rest.row(2).maxCoeff();
    const double rest_floor = rest.row(2).minCoeff();
    double floor = std::numeric_limits<double>::infinity();
    std::vector<double> tops;
    for (Eigen::Index t : chosen) {
      double top = -std::numeric_limits<double>::infinity();
      for (int m = 0; m < n; ++m)
        if (seen_at(t, m)) floor = std::min(floor, at(t, m).z()), top = std::max(top, at(t, m).z());
      tops.push_back(top);
    }
    const double height = median(tops) - floor;
    if (!(height > 0)) return std::nullopt;
    const double scale = (rest_top - rest_floor) / height;
    std::vector<std::pair<FrameFit, std::vector<int>>> fits;
    *mean_cost = 0;
    for (Eigen::Index t : chosen) {
      std::vector<int> index;
      for (int m = 0; m < n; ++m)
        if (seen_at(t, m)) index.push_back(m);
      Eigen::Matrix3Xd seen(3, static_cast<Eigen::Index>(index.size()));
      for (std::size_t i = 0; i < index.size(); ++i) {
        const Eigen::Vector3d p = at(t, index[i]);
        seen.col(static_cast<Eigen::Index>(i)) =
            Eigen::Vector3d(scale * p.x(), scale * p.y(), scale * (p.z() - floor) + rest_floor);
      }
      fits.emplace_back(fit_frame(seen, rest, waist, core), index);
      *mean_cost += fits.back().first.cost / static_cast<double>(chosen.size());
    }
    // The frames nearest the rest pose vote (the better half of the fits): a dance's far reaches fit worst.
    std::sort(fits.begin(), fits.end(),
              [](const auto& a, const auto& b) { return a.first.cost < b.first.cost; });
    fits.resize((fits.size() + 2) / 3);
    const double voters = static_cast<double>(fits.size());
    Eigen::MatrixXd votes = Eigen::MatrixXd::Zero(kBodyMarkerCount, n);
    for (const auto& [fit, index] : fits)
      for (int b = 0; b < kBodyMarkerCount; ++b)
        if (fit.marker[b] >= 0) votes(b, index[fit.marker[b]]) += 1;
    // One labelling that the most frames agree on; a body marker with too little agreement stays unassigned.
    Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(kBodyMarkerCount, n + kBodyMarkerCount, -voters / 3);
    cost.leftCols(n) = -votes;
    const std::vector<int> assigned = assign_by_least_cost(cost);
    GeometricLabels out;
    out.frames_used = static_cast<int>(fits.size());
    out.marker.assign(kBodyMarkerCount, -1);
    out.confidence.assign(kBodyMarkerCount, 0.0);
    for (int b = 0; b < kBodyMarkerCount; ++b)
      if (assigned[b] < n) {
        out.marker[b] = assigned[b];
        out.confidence[b] = votes(b, assigned[b]) / voters;
        out.agreed += out.confidence[b] >= kGeometricAgreed;
      }
    return out;
  };

  // Up: the readers turn a file Z up when it says which axis is up; one that does not (a PhoeniX C3D) stands
  // along the axis of the markers' largest extent, up either way along it: the way whose fits cost less.
  const Eigen::Index axis = largest_extent_axis(take, chosen);
  std::optional<GeometricLabels> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (double sign : {1.0, -1.0}) {
    if (axis == 2 && sign < 0) continue;  // Z up as read: the readers' up is trusted
    const Eigen::Matrix3d turn =
        Eigen::Quaterniond::FromTwoVectors(sign * Eigen::Vector3d::Unit(axis), Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    double mean_cost = 0;
    auto labels = label_turned(turn, &mean_cost);
    if (labels && mean_cost < best_cost) best = std::move(labels), best_cost = mean_cost;
  }
  if (!best) return make_error(ErrorCode::kNotEnoughData, "the markers have no height to label them by");
  return *best;
}

std::vector<std::pair<std::string, std::string>> geometric_label_parts(const GeometricLabels& labels,
                                                                       const Take& take) {
  std::vector<std::pair<std::string, std::string>> parts;
  for (int b = 0; b < kBodyMarkerCount; ++b)
    if (labels.marker[b] >= 0)
      parts.emplace_back(body_model().markers[b].name, take.labels[labels.marker[b]]);
  return parts;
}

}  // namespace keypose
