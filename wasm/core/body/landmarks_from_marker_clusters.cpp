#include "core/body/landmarks_from_marker_clusters.h"

#include <array>
#include <cctype>
#include <limits>
#include <map>
#include <optional>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "core/body/body_model.h"
#include "core/body/foot_forward.h"
#include "core/body/marker_set_aliases.h"

namespace keypose {

namespace {

enum Segment {
  kPelvis,
  kThorax,
  kHead,
  kShoulder,
  kUpperArm,
  kForearm,
  kHand,
  kThigh,
  kShank,
  kFoot,
  kSegments
};
enum Side { kNone, kLeft, kRight };
constexpr int kFirstSided = kShoulder;

int segment_of(const std::string& word) {
  static const std::map<std::string, int> kWords = {
      {"HIP", kPelvis},        {"HIPS", kPelvis},   {"PV", kPelvis},       {"PELVIS", kPelvis},
      {"PEL", kPelvis},        {"WAIST", kPelvis},  {"CHEST", kThorax},    {"TORSO", kThorax},
      {"TRUNK", kThorax},      {"THORAX", kThorax}, {"BACK", kThorax},     {"HEAD", kHead},
      {"SHOULDER", kShoulder}, {"SHO", kShoulder},  {"UARM", kUpperArm},   {"UPPERARM", kUpperArm},
      {"UA", kUpperArm},       {"FARM", kForearm},  {"FOREARM", kForearm}, {"FA", kForearm},
      {"HAND", kHand},         {"THIGH", kThigh},   {"TH", kThigh},        {"SHIN", kShank},
      {"SHANK", kShank},       {"SK", kShank},      {"FOOT", kFoot},       {"FT", kFoot}};
  const auto it = kWords.find(word);
  return it == kWords.end() ? -1 : it->second;
}

// The cluster (segment, side) a label belongs to, or segment -1.
std::pair<int, int> cluster_of(const std::string& label) {
  const std::string name = marker_base_name(label);
  std::size_t end = name.size();
  while (end > 0 && std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
  if (end == name.size()) return {-1, kNone};  // no number: a named landmark, not a cluster marker
  while (end > 0 && (name[end - 1] == '_' || name[end - 1] == '-')) --end;
  const std::string stem = name.substr(0, end);
  if (const int s = segment_of(stem); s >= 0 && s < kFirstSided) return {s, kNone};
  for (const auto& [prefix, side] :
       {std::pair<const char*, int>{"LEFT", kLeft}, {"RIGHT", kRight}, {"L", kLeft}, {"R", kRight}}) {
    const std::string p = prefix;
    if (stem.rfind(p, 0) != 0) continue;
    std::string rest = stem.substr(p.size());
    if (!rest.empty() && rest[0] == '_') rest.erase(0, 1);
    if (const int s = segment_of(rest); s >= 0) return {s, s < kFirstSided ? kNone : side};
  }
  return {-1, kNone};
}

const char* kSegmentNames[kSegments] = {"pelvis",  "thorax", "head",  "shoulder", "upper-arm",
                                        "forearm", "hand",   "thigh", "shank",    "foot"};

struct Cluster {
  std::vector<int> markers;
  MatrixRX centre;  // #frames by 3
  std::vector<char> valid;
  std::string labels;  // "Skeleton_LThigh1, Skeleton_LThigh2"
};

using Vec = Eigen::Vector3d;

// Without a shank cluster the knee is this share of the way from the thigh cluster's centre to the foot's
// (the rest pose's thigh marker, knee and mid-foot heights: (0.76 − 0.52) / (0.76 − 0.045)).
constexpr double kKneeWithoutShank = 0.34;

}  // namespace

Result<ClusterLandmarks> landmarks_from_marker_clusters(const Take& take) {
  std::map<int, Cluster> clusters;  // key: 3·segment + side
  int cluster_markers = 0;
  bool optitrack = false;
  for (int m = 0; m < take.marker_count(); ++m) {
    const auto [segment, side] = cluster_of(take.labels[m]);
    if (segment < 0) continue;
    ++cluster_markers;
    Cluster& c = clusters[3 * segment + side];
    c.markers.push_back(m);
    c.labels += (c.labels.empty() ? "" : ", ") + take.labels[m];
    const std::string& l = take.labels[m];
    const auto colon = l.find_last_of(':');
    optitrack |= l.compare(colon == std::string::npos ? 0 : colon + 1, 8, "Skeleton") == 0;
  }
  auto has = [&](int segment, int side = kNone) { return clusters.count(3 * segment + side) > 0; };
  bool pair = false;
  for (int s = kFirstSided; s < kSegments; ++s) pair |= has(s, kLeft) && has(s, kRight);
  if (cluster_markers < 4 || !pair)
    return make_error(ErrorCode::kUnsupportedFormat, "the labels are not a set of numbered segment clusters");
  if (!has(kPelvis))
    return make_error(
        ErrorCode::kNotEnoughData,
        "segment marker clusters without a pelvis cluster (HIP1…, PV1…): the body frame needs it");

  const Eigen::Index frames = take.positions.rows();
  const bool have_valid = take.valid.rows() == frames;
  for (auto& [key, c] : clusters) {
    c.centre = MatrixRX::Zero(frames, 3);
    c.valid.assign(frames, 1);
    for (Eigen::Index t = 0; t < frames; ++t) {
      for (int m : c.markers) {
        c.centre.row(t) += take.positions.block<1, 3>(t, 3 * m).cast<double>();
        if (have_valid && !take.valid(t, m)) c.valid[t] = 0;
      }
      c.centre.row(t) /= static_cast<double>(c.markers.size());
    }
  }
  auto centre = [&](int segment, int side, Eigen::Index t) -> Vec {
    return clusters.at(3 * segment + side).centre.row(t).transpose();
  };
  auto ok = [&](int segment, int side, Eigen::Index t) {
    return has(segment, side) && clusters.at(3 * segment + side).valid[t];
  };

  // The limbs' left→right axis per frame (zero when no pair is seen), and from it the side of each pelvis
  // marker, read over the whole take: the pelvis cluster is rigid, so a marker stays on its side.
  Cluster& pelvis = clusters.at(3 * kPelvis);
  auto lateral = [&](Eigen::Index t) {
    Vec sum = Vec::Zero();
    for (int s = kFirstSided; s < kSegments; ++s)
      if (ok(s, kLeft, t) && ok(s, kRight, t)) sum += centre(s, kRight, t) - centre(s, kLeft, t);
    return sum;
  };
  std::vector<double> side_score(pelvis.markers.size(), 0.0);
  for (Eigen::Index t = 0; t < frames; ++t) {
    const Vec across = lateral(t);
    if (!pelvis.valid[t] || across.norm() < 1e-6) continue;
    for (std::size_t i = 0; i < pelvis.markers.size(); ++i)
      side_score[i] += (take.positions.block<1, 3>(t, 3 * pelvis.markers[i]).transpose().cast<double>() -
                        centre(kPelvis, kNone, t))
                           .dot(across.normalized());
  }
  double widest = 0;
  for (double s : side_score) widest = std::max(widest, std::abs(s));
  std::vector<int> left_markers,
      right_markers;  // markers clearly on one side (a front or back one is neither)
  for (std::size_t i = 0; i < side_score.size(); ++i) {
    if (side_score[i] < -0.3 * widest) left_markers.push_back(pelvis.markers[i]);
    if (side_score[i] > 0.3 * widest) right_markers.push_back(pelvis.markers[i]);
  }
  auto mean_of = [&](const std::vector<int>& markers, Eigen::Index t) {
    Vec sum = Vec::Zero();
    for (int m : markers) sum += take.positions.block<1, 3>(t, 3 * m).transpose().cast<double>();
    return Vec(sum / static_cast<double>(markers.size()));
  };

  const BodyModel& model = body_model();
  auto rest = [&](const char* name) { return model.markers[model.index_of(name)].rest; };
  auto rest_mean = [&](std::initializer_list<const char*> names) {
    Vec sum = Vec::Zero();
    for (const char* n : names) sum += rest(n);
    return Vec(sum / static_cast<double>(names.size()));
  };
  auto frame_of = [](const Vec& right, const Vec& up) {
    const Vec z = up.normalized();
    const Vec x = (right - right.dot(z) * z).normalized();
    Eigen::Matrix3d axes;
    axes << x, z.cross(x), z;
    return axes;
  };

  // The landmarks, each a column of #frames by 3 with its validity and its source.
  struct Landmark {
    std::string name;
    MatrixRX position;
    std::vector<char> valid;
    std::string source;
  };
  std::vector<Landmark> landmarks;
  landmarks.reserve(2 * kBodyMarkerCount);  // no reallocation: the references below stay valid
  auto add = [&](const std::string& name, const std::string& source) -> Landmark& {
    landmarks.push_back({name, MatrixRX::Zero(frames, 3), std::vector<char>(frames, 0), source});
    return landmarks.back();
  };
  const char* side_letter[3] = {"", "L", "R"};

  std::vector<Eigen::Matrix3d> pelvis_axes(frames, Eigen::Matrix3d::Identity());
  std::vector<char> pelvis_ok(frames, 0);
  std::vector<Vec> trunk_origin(frames, Vec::Zero());
  std::vector<Eigen::Matrix3d> trunk_axes(frames, Eigen::Matrix3d::Identity());
  for (Eigen::Index t = 0; t < frames; ++t) {
    if (!pelvis.valid[t]) continue;
    const Vec p = centre(kPelvis, kNone, t);
    Vec right = !left_markers.empty() && !right_markers.empty()
                    ? Vec(mean_of(right_markers, t) - mean_of(left_markers, t))
                    : lateral(t);
    Vec up = Vec::Zero();
    if (ok(kThorax, kNone, t))
      up = centre(kThorax, kNone, t) - p;
    else if (ok(kHead, kNone, t))
      up = centre(kHead, kNone, t) - p;
    else
      for (int s : {kThigh, kShank, kFoot})
        for (int side : {kLeft, kRight})
          if (ok(s, side, t)) up += p - centre(s, side, t);
    if (right.norm() < 1e-6 || up.norm() < 1e-6) continue;
    pelvis_axes[t] = frame_of(right, up);
    pelvis_ok[t] = pelvis_axes[t].allFinite();  // not when the left→right axis points up
  }

  const Vec waist_centre = model.rest_center();
  for (const char* n : {"LFWT", "RFWT", "LBWT", "RBWT"}) {
    Landmark& l = add(n, pelvis.labels + " (pelvis cluster)");
    for (Eigen::Index t = 0; t < frames; ++t) {
      if (!pelvis_ok[t]) continue;
      l.position.row(t) = (centre(kPelvis, kNone, t) + pelvis_axes[t] * (rest(n) - waist_centre)).transpose();
      l.valid[t] = 1;
    }
  }
  std::vector<char> trunk_ok(frames, 0);
  if (has(kThorax)) {
    const auto names = {"C7", "CLAV", "STRN", "T10"};
    const Vec trunk_rest = rest_mean(names);
    std::vector<Landmark*> trunk;
    for (const char* n : names)
      trunk.push_back(&add(n, clusters.at(3 * kThorax).labels + " (thorax cluster)"));
    for (Eigen::Index t = 0; t < frames; ++t) {
      if (!pelvis_ok[t] || !ok(kThorax, kNone, t)) continue;
      const Vec p = centre(kPelvis, kNone, t), forward = pelvis_axes[t].col(1);
      Vec thorax = centre(kThorax, kNone, t);
      thorax -= (thorax - p).dot(forward) * forward;  // a cluster on the chest or the back: onto the mid-line
      const bool shoulders = ok(kShoulder, kLeft, t) && ok(kShoulder, kRight, t);
      const Vec right = shoulders ? Vec(centre(kShoulder, kRight, t) - centre(kShoulder, kLeft, t))
                                  : Vec(pelvis_axes[t].col(0));
      trunk_axes[t] = frame_of(right, thorax - p);
      if (!trunk_axes[t].allFinite()) trunk_axes[t] = pelvis_axes[t];
      trunk_origin[t] = thorax;
      trunk_ok[t] = 1;
      int i = 0;
      for (const char* n : names) {
        trunk[i]->position.row(t) = (thorax + trunk_axes[t] * (rest(n) - trunk_rest)).transpose();
        trunk[i++]->valid[t] = 1;
      }
    }
  }
  if (has(kHead)) {
    const auto names = {"LFHD", "RFHD", "LBHD", "RBHD"};
    const Vec head_rest = rest_mean(names);
    std::vector<Landmark*> head;
    for (const char* n : names) head.push_back(&add(n, clusters.at(3 * kHead).labels + " (head cluster)"));
    for (Eigen::Index t = 0; t < frames; ++t) {
      if (!pelvis_ok[t] || !ok(kHead, kNone, t)) continue;
      const Vec h = centre(kHead, kNone, t);
      const Vec below = trunk_ok[t] ? trunk_origin[t] : Vec(centre(kPelvis, kNone, t));
      const Eigen::Matrix3d axes =
          frame_of(trunk_ok[t] ? trunk_axes[t].col(0) : pelvis_axes[t].col(0), h - below);
      int i = 0;
      for (const char* n : names) {
        head[i]->position.row(t) = (h + axes * (rest(n) - head_rest)).transpose();
        head[i++]->valid[t] = 1;
      }
    }
  }

  // Limb landmarks: a point a fraction of the way from one cluster centre to another.
  auto between = [&](const std::string& name, int side, int from, int to, double fraction) {
    if (!has(from, side) || !has(to, side)) return;
    const std::string source =
        fraction == 0 ? clusters.at(3 * from + side).labels + " (" + kSegmentNames[from] + " cluster)"
                      : std::string(kSegmentNames[from]) + " → " + kSegmentNames[to] + " clusters, " +
                            std::to_string(static_cast<int>(100 * fraction)) + " %";
    Landmark& l = add(side_letter[side] + name, source);
    for (Eigen::Index t = 0; t < frames; ++t) {
      if (!ok(from, side, t) || !ok(to, side, t)) continue;
      l.position.row(t) =
          ((1 - fraction) * centre(from, side, t) + fraction * centre(to, side, t)).transpose();
      l.valid[t] = 1;
    }
  };
  auto find = [&](const std::string& name) -> Landmark* {
    for (auto& l : landmarks)
      if (l.name == name) return &l;
    return nullptr;
  };
  // A foot cluster of two or more markers carries the heel, toe and fifth metatarsal (and the ankle when no
  // shank cluster gives it): placed by their rest offsets in the frame where the foot is farthest below the
  // pelvis (standing on it, flat: front by foot_forward from under the shank or thigh cluster, up the
  // pelvis's),
  // then moved rigidly with the cluster (the rotation that best carries its markers there, Kabsch).
  auto add_foot_landmarks = [&](int side, bool ankle) {
    if (!has(kFoot, side)) return;
    const Cluster& foot = clusters.at(3 * kFoot + side);
    if (foot.markers.size() < 2) return;
    auto marker = [&](int m, Eigen::Index t) {
      return Vec(take.positions.block<1, 3>(t, 3 * m).transpose().cast<double>());
    };
    const int leg = has(kShank, side) ? kShank : kThigh;
    if (!has(leg, side)) return;
    const Cluster& above = clusters.at(3 * leg + side);
    // Standing on the foot: within 3 cm of its lowest below the pelvis; of those frames, the one whose foot
    // points most along the pelvis's front (a dancer's foot turns out, and back, on the way).
    auto below = [&](Eigen::Index t) {
      return (pelvis.centre.row(t) - foot.centre.row(t)).dot(pelvis_axes[t].col(2).transpose());
    };
    auto usable = [&](Eigen::Index t) { return foot.valid[t] && above.valid[t] && pelvis_ok[t]; };
    double lowest = -std::numeric_limits<double>::infinity();
    for (Eigen::Index t = 0; t < frames; ++t)
      if (usable(t)) lowest = std::max(lowest, below(t));
    Eigen::Index t0 = -1;
    Vec forward = Vec::Zero();
    double along_pelvis = -2;
    for (Eigen::Index t = 0; t < frames; ++t) {
      if (!usable(t) || below(t) < lowest - 0.03) continue;
      std::vector<Vec> markers;
      for (int m : foot.markers) markers.push_back(marker(m, t));
      const Vec f = foot_forward(markers, centre(leg, side, t), pelvis_axes[t].col(2));
      if (f.norm() < 0.05) continue;
      if (const double d = f.normalized().dot(pelvis_axes[t].col(1)); d > along_pelvis)
        along_pelvis = d, forward = f, t0 = t;
    }
    if (t0 < 0) return;
    if (along_pelvis < 0) forward = -forward;  // the leg's cluster stands off the ankle: the pelvis tells
    const Vec up = pelvis_axes[t0].col(2), c0 = foot.centre.row(t0).transpose();
    const Eigen::Matrix3d axes = frame_of(forward.normalized().cross(up), up);
    const auto names = {"ANK", "HEE", "TOE", "MT5"};
    const std::string s = side_letter[side];
    const Vec foot_rest = rest_mean({side == kLeft ? "LANK" : "RANK", side == kLeft ? "LHEE" : "RHEE",
                                     side == kLeft ? "LTOE" : "RTOE", side == kLeft ? "LMT5" : "RMT5"});
    Eigen::Matrix3Xd reference(3, static_cast<Eigen::Index>(foot.markers.size()));
    for (std::size_t i = 0; i < foot.markers.size(); ++i)
      reference.col(static_cast<Eigen::Index>(i)) = marker(foot.markers[i], t0) - c0;
    // Two markers fix the foot's long axis only: about it, the foot turns with the pelvis's up.
    auto two_marker_frame = [&](Eigen::Index t) {
      const Vec along = marker(foot.markers[1], t) - marker(foot.markers[0], t);
      return frame_of(along.cross(pelvis_axes[t].col(2)), pelvis_axes[t].col(2));
    };
    const Eigen::Matrix3d frame0 = two_marker_frame(t0);
    // The foot's turn from t0 to t: the rotation that best carries its markers there (Kabsch), or with two
    // markers the turn of their frame.
    auto turn_at = [&](Eigen::Index t) -> std::optional<Eigen::Matrix3d> {
      if (!foot.valid[t]) return std::nullopt;
      if (foot.markers.size() == 2) {
        if (!pelvis_ok[t]) return std::nullopt;
        const Eigen::Matrix3d r = two_marker_frame(t) * frame0.transpose();
        return r.allFinite() ? std::optional<Eigen::Matrix3d>(r) : std::nullopt;
      }
      const Vec c = foot.centre.row(t).transpose();
      Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
      for (std::size_t i = 0; i < foot.markers.size(); ++i)
        h += reference.col(static_cast<Eigen::Index>(i)) * (marker(foot.markers[i], t) - c).transpose();
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
      d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
      return Eigen::Matrix3d(svd.matrixV() * d * svd.matrixU().transpose());
    };
    std::vector<std::optional<Eigen::Matrix3d>> turns(frames);
    for (Eigen::Index t = 0; t < frames; ++t) turns[t] = turn_at(t);
    for (const char* n : names) {
      if (std::string(n) == "ANK" && !ankle) continue;
      const std::string name = s + n;
      const Vec offset = axes * (rest(name.c_str()) - foot_rest);
      Landmark& l = add(name, foot.labels + " (foot cluster)");
      for (Eigen::Index t = 0; t < frames; ++t) {
        if (!turns[t]) continue;
        l.position.row(t) = (foot.centre.row(t).transpose() + *turns[t] * offset).transpose();
        l.valid[t] = 1;
      }
    }
  };
  // Without a shoulder cluster the shoulders ride on the thorax cluster, by their rest offsets in its frame.
  auto shoulder_on_thorax = [&](int side) {
    const std::string name = std::string(side_letter[side]) + "SHO";
    const Vec trunk_rest = rest_mean({"C7", "CLAV", "STRN", "T10"});
    Landmark& l = add(name, clusters.at(3 * kThorax).labels + " (thorax cluster)");
    for (Eigen::Index t = 0; t < frames; ++t) {
      if (!trunk_ok[t]) continue;
      l.position.row(t) = (trunk_origin[t] + trunk_axes[t] * (rest(name.c_str()) - trunk_rest)).transpose();
      l.valid[t] = 1;
    }
  };
  for (int side : {kLeft, kRight}) {
    const std::string s = side_letter[side];
    if (has(kShoulder, side))
      between("SHO", side, kShoulder, kShoulder, 0);
    else if (has(kThorax) && (has(kUpperArm, side) || has(kHand, side)))
      shoulder_on_thorax(side);
    if (has(kForearm, side))
      between("ELB", side, kUpperArm, kForearm, 0.5);
    else
      between("ELB", side, kUpperArm, kHand, 0.25);
    if (has(kForearm, side))
      between("WRA", side, kForearm, kHand, 0.5);
    else
      between("WRA", side, kHand, kHand, 0);
    if (Landmark* wrist = find(s + "WRA")) {
      Landmark copy = *wrist;
      copy.name = s + "WRB";
      landmarks.push_back(copy);
      if (Landmark* elbow = find(s + "ELB")) {
        Landmark fin{s + "FIN", MatrixRX::Zero(frames, 3), std::vector<char>(frames, 0),
                     "0.08 m beyond the wrist along the forearm"};
        wrist = find(s + "WRA");
        for (Eigen::Index t = 0; t < frames; ++t) {
          if (!wrist->valid[t] || !elbow->valid[t]) continue;
          const Vec w = wrist->position.row(t).transpose(), e = elbow->position.row(t).transpose();
          fin.position.row(t) = (w + 0.08 * (w - e).normalized()).transpose();
          fin.valid[t] = 1;
        }
        landmarks.push_back(std::move(fin));
      }
    }
    if (side == kLeft) between("THI", side, kThigh, kThigh, 0);
    if (has(kShank, side)) {
      between("KNE", side, kThigh, kShank, 0.5);
      between("ANK", side, kShank, kFoot, 0.75);
    } else {
      between("KNE", side, kThigh, kFoot, kKneeWithoutShank);
    }
    add_foot_landmarks(side, !has(kShank, side));
  }

  ClusterLandmarks out;
  out.set = optitrack ? "OptiTrack Skeleton clusters" : "segment marker clusters";
  out.note =
      "marker clusters (" + std::to_string(clusters.size()) +
      " segments): each landmark from its segment cluster's centre, the mean of the cluster's markers "
      "(rigid on the segment); joints between clusters are estimated (knee midway thigh–shank, or a third "
      "of the way thigh→foot; ankle 3/4 shank→foot, or on the foot cluster with heel and toes; elbow 1/4 "
      "upper arm→hand; shoulders on the thorax cluster when none of their own), not measured";
  Take& lt = out.take;
  lt.fps = take.fps;
  lt.format = take.format;
  lt.subject = take.subject;
  lt.source_unit = take.source_unit;
  lt.source_up_axis = take.source_up_axis;
  lt.positions.resize(frames, 3 * static_cast<Eigen::Index>(landmarks.size()));
  lt.valid.resize(frames, static_cast<Eigen::Index>(landmarks.size()));
  for (std::size_t i = 0; i < landmarks.size(); ++i) {
    lt.labels.push_back(landmarks[i].name);
    out.sources.push_back(landmarks[i].source);
    lt.positions.middleCols(3 * i, 3) = landmarks[i].position.cast<float>();
    for (Eigen::Index t = 0; t < frames; ++t) lt.valid(t, i) = landmarks[i].valid[t];
  }
  return out;
}

}  // namespace keypose
