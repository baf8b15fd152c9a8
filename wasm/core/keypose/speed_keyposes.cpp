#include "core/keypose/speed_keyposes.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/body/body_frame.h"
#include "core/body/body_model.h"

namespace keypose {

namespace {

// track: #frames by 3. Speed by central differences (one-sided at the ends).
std::vector<double> speed_of(const Eigen::MatrixX3d& track, double fps) {
  const Eigen::Index n = track.rows();
  std::vector<double> s(static_cast<size_t>(n));
  for (Eigen::Index t = 0; t < n; ++t) {
    const Eigen::Index a = t > 0 ? t - 1 : 0, b = t + 1 < n ? t + 1 : n - 1;
    s[static_cast<size_t>(t)] = (track.row(b) - track.row(a)).norm() * fps / static_cast<double>(b - a);
  }
  return s;
}

// p: the body motion's floats or body-frame doubles; the track in double.
template <typename Positions>
Eigen::MatrixX3d mean_track(const Positions& p, const std::vector<int>& markers,
                            const std::vector<double>& w) {
  Eigen::MatrixX3d track = Eigen::MatrixX3d::Zero(p.rows(), 3);
  double total = 0;
  for (size_t k = 0; k < markers.size(); ++k) {
    track += w[k] * p.template middleCols<3>(3 * markers[k]).template cast<double>();
    total += w[k];
  }
  return track / total;
}

double mean_of(const std::vector<double>& s) {
  return std::accumulate(s.begin(), s.end(), 0.0) / static_cast<double>(s.size());
}

// Local minima below the minimum-speed threshold with a clear movement (maximum above max_thr) between
// consecutive ones; of two minima without such a movement between them the lower is kept.
std::vector<int> stop_candidates(const std::vector<double>& s, double min_thr, double max_thr) {
  std::vector<int> kept;
  const int n = static_cast<int>(s.size());
  int last = -1;
  for (int t = 1; t + 1 < n; ++t) {
    if (!(s[t] <= s[t - 1] && s[t] <= s[t + 1] && s[t] < min_thr)) continue;
    if (last < 0) {
      kept.push_back(t);
    } else if (*std::max_element(s.begin() + last, s.begin() + t + 1) > max_thr) {
      kept.push_back(t);
    } else if (s[t] < s[last]) {
      kept.back() = t;
    } else {
      continue;
    }
    last = kept.back();
  }
  return kept;
}

// Rise and fall of the foot speed around each movement; a movement whose area (distance moved) exceeds the
// length threshold gives two candidates: the frame before it rises and the frame it has fallen.
std::vector<int> foot_candidates(const std::vector<double>& s, double moving_thr, double length_m,
                                 double fps) {
  std::vector<int> out;
  const int n = static_cast<int>(s.size());
  int t = 0;
  while (t < n) {
    if (s[t] <= moving_thr) {
      ++t;
      continue;
    }
    const int rise = t;
    double area = 0;
    while (t < n && s[t] > moving_thr) area += s[t++] / fps;
    if (area > length_m) {
      if (rise > 0) out.push_back(rise - 1);
      if (t < n) out.push_back(t);
    }
  }
  return out;
}

// The candidate of `frames` nearest to `beat_frame` within `distance` frames, or -1.
int nearest(const std::vector<int>& frames, double beat_frame, double distance) {
  int best = -1;
  for (int f : frames)
    if (std::abs(f - beat_frame) <= distance &&
        (best < 0 || std::abs(f - beat_frame) < std::abs(best - beat_frame)))
      best = f;
  return best;
}

}  // namespace

Result<SpeedKeyposes> speed_keyposes(const BodyMotion& motion, const BeatGrid& beats,
                                     const SpeedKeyposeOptions& options) {
  const MatrixRXf& p = motion.positions;
  if (p.cols() != 3 * kBodyMarkerCount)
    return make_error(
        ErrorCode::kInvalidArgument,
        "speed_keyposes: positions have " + std::to_string(p.cols()) + " columns, expected 3·33 = 99");
  if (p.rows() < 3)
    return make_error(ErrorCode::kEmptyInput,
                      "speed_keyposes: " + std::to_string(p.rows()) + " frames, need at least 3");
  if (!(motion.fps > 0) || !std::isfinite(motion.fps))
    return make_error(ErrorCode::kInvalidArgument, "speed_keyposes: the motion has no valid frame rate");
  if (!(options.min_speed > 0) || !(options.max_speed > 0) || !(options.foot_moving > 0) ||
      !(options.foot_length_m >= 0) || !(options.distance_s >= 0) || options.min_moving_parts < 0)
    return make_error(ErrorCode::kInvalidArgument, "speed_keyposes: thresholds must be positive");

  const BodyModel& model = body_model();
  const double fps = motion.fps;
  const MatrixRX body = to_body_frame(p, body_frames(p));
  SpeedKeyposes out;
  for (const EndEffector& e : model.end_effectors) {
    const std::vector<double> equal(e.markers.size(), 1.0);
    if (e.name == "left_hand") out.speeds[kLeftHand] = speed_of(mean_track(body, e.markers, equal), fps);
    if (e.name == "right_hand") out.speeds[kRightHand] = speed_of(mean_track(body, e.markers, equal), fps);
    if (e.name == "left_foot") out.speeds[kLeftFoot] = speed_of(mean_track(p, e.markers, equal), fps);
    if (e.name == "right_foot") out.speeds[kRightFoot] = speed_of(mean_track(p, e.markers, equal), fps);
  }
  std::vector<int> all(kBodyMarkerCount);
  std::vector<double> mass(kBodyMarkerCount);
  for (int m = 0; m < kBodyMarkerCount; ++m) {
    all[m] = m;
    mass[m] = model.markers[static_cast<size_t>(m)].mass_weight;
  }
  out.speeds[kCenterOfMass] = speed_of(mean_track(p, all, mass), fps);

  for (int part = 0; part < kSpeedPartCount; ++part) {
    const std::vector<double>& s = out.speeds[part];
    if (s.empty()) continue;  // the body model names every end effector; guards a changed model file
    const double typical = mean_of(s);
    out.candidates[part] = (part == kLeftFoot || part == kRightFoot)
                               ? foot_candidates(s, options.foot_moving * typical, options.foot_length_m, fps)
                               : stop_candidates(s, options.min_speed * typical, options.max_speed * typical);
  }

  // Refinement by the beat, then "CoM AND at least two moving parts stop at the same time".
  const double distance = options.distance_s * fps;
  int previous = -1;
  for (size_t j = 0; j < beats.times_s.size(); ++j) {
    const double beat_frame = beats.times_s[j] * fps;
    const int com = nearest(out.candidates[kCenterOfMass], beat_frame, distance);
    if (com < 0 || com == previous) continue;
    int stopped = 0;
    for (int part : {kLeftHand, kRightHand, kLeftFoot, kRightFoot})
      if (nearest(out.candidates[part], beat_frame, distance) >= 0) ++stopped;
    if (stopped < options.min_moving_parts) continue;
    out.keyposes.push_back({com, com / fps, static_cast<int>(j), KeyposeSource::kSpeed});
    previous = com;
  }
  return out;
}

}  // namespace keypose
