#include "core/body/map_joints_to_body.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>

#include <Eigen/Geometry>

#include "core/body/body_model.h"
#include "core/body/map_humanoid_joints.h"

namespace keypose {

namespace {

struct Resolved {
  std::array<int, kKeypointCount> column{};  // joint index per keypoint, -1 when absent
  std::string family;
};

// The pose the hierarchy is read in: the first frame whose joints spread at least half as far as in the most
// spread of up to 64 frames sampled over the take (a pose-estimation take may begin with every joint at 0).
MatrixRX rest_pose(const Take& take) {
  const Eigen::Index frames = take.positions.rows(), joints = take.positions.cols() / 3;
  if (frames == 0 || joints == 0) return MatrixRX();
  auto spread = [&](Eigen::Index t) {
    const auto row = take.positions.row(t);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
    for (Eigen::Index j = 0; j < joints; ++j) {
      const Eigen::Vector3d p(row(3 * j), row(3 * j + 1), row(3 * j + 2));
      if (p.allFinite()) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
    return (hi - lo).allFinite() ? (hi - lo).norm() : 0.0;
  };
  const Eigen::Index step = std::max<Eigen::Index>(1, frames / 64);
  double most = 0;
  for (Eigen::Index t = 0; t < frames; t += step) most = std::max(most, spread(t));
  for (Eigen::Index t = 0; t < frames; ++t)
    if (spread(t) >= 0.5 * most) return take.positions.row(t).cast<double>();
  return take.positions.topRows(1).cast<double>();
}

Resolved resolve(const Take& take, std::vector<std::string>* warnings, JointMapping* mapping_out = nullptr) {
  const MatrixRX rest = rest_pose(take);
  const JointMapping m =
      map_humanoid_joints(take.labels, take.parents, rest, take.mapping_override.parts, warnings);
  if (mapping_out) *mapping_out = m;
  Resolved r;
  r.column = m.column;
  r.family = m.rig.empty() ? "humanoid rig" : m.rig;
  if (m.from_hierarchy > 0) r.family += ", " + std::to_string(m.from_hierarchy) + " parts from the hierarchy";
  return r;
}

Eigen::Vector3d unit_or(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback, double min_norm = 1e-6) {
  const double n = v.norm();
  return n > min_norm ? Eigen::Vector3d(v / n) : fallback;
}

Eigen::Vector3d perpendicular(const Eigen::Vector3d& v, const Eigen::Vector3d& axis) {
  return v - v.dot(axis) * axis;
}

// A right-handed frame from a rough right (x) and an up (z): columns x, y = z × x, z.
Eigen::Matrix3d frame_from(const Eigen::Vector3d& right_hint, const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = up;
  const Eigen::Vector3d x =
      unit_or(perpendicular(right_hint, z),
              unit_or(perpendicular(Eigen::Vector3d::UnitX(), z), Eigen::Vector3d::UnitY()));
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = z.cross(x);
  m.col(2) = z;
  return m;
}

}  // namespace

std::string joint_set_name(const std::vector<std::string>& labels) {
  Take names;
  names.labels = labels;
  const Resolved r = resolve(names, nullptr);
  for (int k = 0; k < kEssentialCount; ++k)
    if (r.column[k] < 0) return "";
  return r.family;
}

Result<BodyMotion> map_joints_to_body(const Take& take) {
  const BodyModel& model = body_model();
  const Eigen::Index frames = take.positions.rows();
  if (frames == 0) return make_error(ErrorCode::kEmptyInput, "map joints to body: the take has no frames");
  if (take.positions.cols() != 3 * static_cast<Eigen::Index>(take.labels.size()))
    return make_error(ErrorCode::kInvalidArgument,
                      "map joints to body: positions have " + std::to_string(take.positions.cols()) +
                          " columns for " + std::to_string(take.labels.size()) + " labels");
  std::vector<std::string> mapping_warnings;
  JointMapping mapping;
  const Resolved r = resolve(take, &mapping_warnings, &mapping);
  int essential_found = 0;
  for (int k = 0; k < kEssentialCount; ++k) essential_found += r.column[k] >= 0;
  if (essential_found == 0) {
    std::string some;
    for (std::size_t i = 0; i < take.labels.size() && i < 8; ++i) some += (i ? ", " : "") + take.labels[i];
    if (take.labels.size() > 8) some += ", ... (" + std::to_string(take.labels.size()) + " joints)";
    return make_error(ErrorCode::kUnsupportedFormat,
                      "no body joints recognised among: " + (some.empty() ? "(no joints)" : some));
  }
  for (int k = 0; k < kEssentialCount; ++k)
    if (r.column[k] < 0)
      return make_error(ErrorCode::kUnsupportedFormat,
                        std::string("joint set partly recognised (") + r.family + "): no " +
                            keypoint_name(k) +
                            " found by name or hierarchy; name it with a mapping (--mapping FILE, or the "
                            "app's mapping dialog)");
  const bool has_valid =
      take.valid.rows() == frames && take.valid.cols() == static_cast<Eigen::Index>(take.labels.size());

  BodyMotion out;
  out.fps = take.fps;
  out.positions = MatrixRXf::Zero(frames, 3 * kBodyMarkerCount);
  out.found = ValidityRX::Ones(1, kBodyMarkerCount);
  out.synthesized = ValidityRX::Ones(1, kBodyMarkerCount);
  auto mark_not_found = [&](std::initializer_list<const char*> names) {
    for (const char* n : names) out.found(0, model.index_of(n)) = 0;
  };
  const bool head_from_joints =
      r.column[kHead] >= 0 || (r.column[kHeadLeft] >= 0 && r.column[kHeadRight] >= 0);
  if (!head_from_joints) mark_not_found({"LFHD", "RFHD", "LBHD", "RBHD"});
  if (r.column[kLToe] < 0) mark_not_found({"LTOE", "LMT5", "LHEE"});
  if (r.column[kRToe] < 0) mark_not_found({"RTOE", "RMT5", "RHEE"});

  std::vector<int> used;
  for (int k = 0; k < kKeypointCount; ++k)
    if (r.column[k] >= 0) used.push_back(r.column[k]);
  int invalid_frames = 0;
  std::vector<std::uint8_t> frame_ok(static_cast<std::size_t>(frames), 1);
  auto column_of = [&](const char* name) { return model.index_of(name); };

  for (Eigen::Index t = 0; t < frames; ++t) {
    bool frame_valid = true;
    if (has_valid)
      for (int j : used) frame_valid = frame_valid && take.valid(t, j) != 0;
    if (!frame_valid) {
      frame_ok[static_cast<std::size_t>(t)] = 0;
      ++invalid_frames;
      continue;
    }
    auto at = [&](Keypoint k) -> Eigen::Vector3d {
      return take.positions.block<1, 3>(t, 3 * r.column[k]).transpose().cast<double>();
    };
    auto has = [&](Keypoint k) { return r.column[k] >= 0; };
    auto set = [&](const char* name, const Eigen::Vector3d& p) {
      out.positions.block<1, 3>(t, 3 * column_of(name)) = p.transpose().cast<float>();
    };

    // Pelvis.
    const Eigen::Vector3d l_hip = at(kLHip), r_hip = at(kRHip);
    const Eigen::Vector3d hips = 0.5 * (l_hip + r_hip);
    const Eigen::Vector3d l_sho = at(kLShoulder), r_sho = at(kRShoulder);
    const Eigen::Vector3d neck = has(kNeck) ? at(kNeck) : Eigen::Vector3d(0.5 * (l_sho + r_sho));
    const Eigen::Vector3d trunk_up = unit_or(neck - hips, Eigen::Vector3d::UnitZ());
    const Eigen::Matrix3d pelvis = frame_from(
        r_hip - l_hip,
        unit_or(perpendicular(neck - hips, unit_or(r_hip - l_hip, Eigen::Vector3d::UnitX())), trunk_up));
    auto in_pelvis = [&](double x, double y, double z) -> Eigen::Vector3d {
      return hips + pelvis * Eigen::Vector3d(x, y, z);
    };
    set("LFWT", in_pelvis(-0.12, 0.07, 0.08));
    set("RFWT", in_pelvis(0.12, 0.07, 0.08));
    set("LBWT", in_pelvis(-0.08, -0.12, 0.10));
    set("RBWT", in_pelvis(0.08, -0.12, 0.10));

    // Trunk.
    const Eigen::Matrix3d trunk = frame_from(unit_or(r_sho - l_sho, pelvis.col(0)), trunk_up);
    const Eigen::Vector3d forward = trunk.col(1);
    set("C7", neck + trunk * Eigen::Vector3d(0, -0.07, 0.02));
    set("CLAV", neck + trunk * Eigen::Vector3d(0, 0.07, -0.03));
    set("STRN", hips + 0.63 * (neck - hips) + 0.10 * forward);
    set("T10", hips + 0.54 * (neck - hips) - 0.11 * forward);
    set("LSHO", l_sho + 0.04 * trunk_up);
    set("RSHO", r_sho + 0.04 * trunk_up);

    // Head.
    Eigen::Vector3d head;
    Eigen::Vector3d head_right_hint = trunk.col(0);
    if (has(kHead)) {
      head = at(kHead);
    } else if (has(kHeadLeft) && has(kHeadRight)) {
      head = 0.5 * (at(kHeadLeft) + at(kHeadRight));
    } else {
      head = neck + 0.12 * trunk_up;
    }
    if (has(kHeadLeft) && has(kHeadRight))
      head_right_hint = unit_or(at(kHeadRight) - at(kHeadLeft), head_right_hint);
    Eigen::Vector3d head_up = trunk_up;
    if (has(kHeadTop) && (at(kHeadTop) - head).norm() > 0.05)
      head_up = unit_or(at(kHeadTop) - head, trunk_up);
    const Eigen::Matrix3d head_frame = frame_from(head_right_hint, head_up);
    set("LFHD", head + head_frame * Eigen::Vector3d(-0.06, 0.09, 0.09));
    set("RFHD", head + head_frame * Eigen::Vector3d(0.06, 0.09, 0.09));
    set("LBHD", head + head_frame * Eigen::Vector3d(-0.06, -0.07, 0.06));
    set("RBHD", head + head_frame * Eigen::Vector3d(0.06, -0.07, 0.06));

    // Arms.
    auto arm = [&](Keypoint elbow_k, Keypoint wrist_k, Keypoint hand_k, Keypoint thumb_k, const char* elb,
                   const char* wra, const char* wrb, const char* fin) {
      const Eigen::Vector3d elbow = at(elbow_k), wrist = at(wrist_k);
      const Eigen::Vector3d axis = unit_or(wrist - elbow, -trunk_up);
      Eigen::Vector3d across =
          unit_or(perpendicular(forward, axis), unit_or(perpendicular(trunk_up, axis), pelvis.col(0)));
      if (has(thumb_k)) {
        const Eigen::Vector3d toward_thumb = perpendicular(at(thumb_k) - wrist, axis);
        if (toward_thumb.norm() > 0.01) across = toward_thumb.normalized();
      }
      Eigen::Vector3d along_hand = axis;
      if (has(hand_k) && (at(hand_k) - wrist).norm() > 0.02) along_hand = (at(hand_k) - wrist).normalized();
      set(elb, elbow);
      set(wra, wrist + 0.03 * across);
      set(wrb, wrist - 0.03 * across);
      set(fin, wrist + 0.08 * along_hand);
    };
    arm(kLElbow, kLWrist, kLHand, kLThumb, "LELB", "LWRA", "LWRB", "LFIN");
    arm(kRElbow, kRWrist, kRHand, kRThumb, "RELB", "RWRA", "RWRB", "RFIN");

    // Legs. `outwards` is +1 for the right side (the frames' x points to the performer's right).
    auto leg = [&](Keypoint knee_k, Keypoint ankle_k, Keypoint toe_k, Keypoint heel_k, double outwards,
                   const char* kne, const char* ank, const char* hee, const char* toe, const char* mt5) {
      const Eigen::Vector3d knee = at(knee_k), ankle = at(ankle_k);
      const Eigen::Vector3d shank_up = unit_or(knee - ankle, trunk_up);
      Eigen::Vector3d toe_p = ankle + 0.13 * pelvis.col(1) - 0.05 * pelvis.col(2);
      if (has(toe_k) && (at(toe_k) - ankle).norm() > 0.04) toe_p = at(toe_k);
      const Eigen::Vector3d foot_forward = unit_or(perpendicular(toe_p - ankle, shank_up), pelvis.col(1));
      const Eigen::Vector3d lateral = foot_forward.cross(shank_up);  // the performer's right
      set(kne, knee);
      set(ank, ankle);
      set(toe, toe_p);
      set(hee, has(heel_k) ? at(heel_k) : Eigen::Vector3d(ankle - 0.06 * foot_forward - 0.04 * shank_up));
      set(mt5, ankle + 0.65 * (toe_p - ankle) + outwards * 0.045 * lateral);
    };
    leg(kLKnee, kLAnkle, kLToe, kLHeel, -1, "LKNE", "LANK", "LHEE", "LTOE", "LMT5");
    leg(kRKnee, kRAnkle, kRToe, kRHeel, +1, "RKNE", "RANK", "RHEE", "RTOE", "RMT5");
    set("LTHI", 0.5 * (l_hip + at(kLKnee)) - 0.06 * pelvis.col(0));
  }

  // Frames with an invalid joint: interpolated linearly between the nearest good frames (held at the ends),
  // so that later stages (smoothing, energy) see finite positions; their share is filled_share.
  if (invalid_frames == frames)
    return make_error(ErrorCode::kNotEnoughData, "map joints to body: every frame has an invalid body joint");
  if (invalid_frames > 0) {
    Eigen::Index previous = -1;
    for (Eigen::Index t = 0; t <= frames; ++t) {
      if (t < frames && !frame_ok[static_cast<std::size_t>(t)]) continue;
      for (Eigen::Index g = previous + 1; g < t; ++g) {
        if (previous < 0)
          out.positions.row(g) = out.positions.row(t);
        else if (t == frames)
          out.positions.row(g) = out.positions.row(previous);
        else
          out.positions.row(g) =
              (out.positions.row(previous).cast<double>() +
               (out.positions.row(t).cast<double>() - out.positions.row(previous).cast<double>()) *
                   (static_cast<double>(g - previous) / (t - previous)))
                  .cast<float>();
      }
      previous = t;
    }
    out.filled_share = static_cast<double>(invalid_frames) / static_cast<double>(frames);
  }

  int found = 0;
  for (int m = 0; m < kBodyMarkerCount; ++m) found += out.found(0, m);
  out.warnings.push_back("all 33 body markers are virtual, synthesised from " +
                         std::to_string(take.labels.size()) + " skeleton joints (" + r.family + "); " +
                         std::to_string(found) + " rest on the source's joints");
  if (invalid_frames > 0)
    out.warnings.push_back(std::to_string(invalid_frames) +
                           " frames have an invalid body joint: their markers are interpolated");
  for (auto& w : mapping_warnings) out.warnings.push_back(std::move(w));
  out.mapping.rig = mapping.rig;
  for (int k = 0; k < kKeypointCount; ++k) {
    out.mapping.parts.push_back(keypoint_name(k));
    out.mapping.sources.push_back(mapping.column[k] >= 0 ? take.labels[mapping.column[k]] : "");
    out.mapping.confidence.push_back(mapping.confidence[k]);
  }
  if (!head_from_joints) out.mapping.missing.push_back("head (its markers stand above the neck)");
  return out;
}

}  // namespace keypose
