// A foot cluster of two or more markers carries the heel, toe and fifth metatarsal (and the ankle when no
// shank cluster gives it): placed by their rest offsets in the frame where the foot is farthest below the
// pelvis (standing on it, flat: front by foot_forward from under the shank or thigh cluster, up the
// pelvis's), then moved rigidly with the cluster (the rotation that best carries its markers there, Kabsch).
#include <limits>
#include <optional>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "core/body/foot_forward.h"
#include "core/body/segment_clusters.h"

namespace keypose::segment_clusters {

namespace {

// The frame the foot's rest offsets are placed in.
struct FootReference {
  Eigen::Index frame = -1;  // -1: no frame where the foot stands and shows its front
  Eigen::Matrix3d axes;     // x right, y the foot's front, z the pelvis's up
};

// Standing on the foot: within 3 cm of its lowest below the pelvis; of those frames, the one whose foot
// points most along the pelvis's front (a dancer's foot turns out, and back, on the way).
FootReference standing_frame(const Take& take, const SegmentClusters& clusters, const BodyFrames& frames,
                             const Cluster& foot, int leg, int side) {
  const Cluster& pelvis = clusters.at(kPelvis);
  const Cluster& above = clusters.at(leg, side);
  auto below = [&](Eigen::Index t) {
    return (pelvis.centre.row(t) - foot.centre.row(t)).dot(frames.pelvis_axes[t].col(2).transpose());
  };
  auto usable = [&](Eigen::Index t) { return foot.valid[t] && above.valid[t] && frames.pelvis_ok[t]; };
  const Eigen::Index count = take.positions.rows();
  double lowest = -std::numeric_limits<double>::infinity();
  for (Eigen::Index t = 0; t < count; ++t)
    if (usable(t)) lowest = std::max(lowest, below(t));
  FootReference out;
  Vec forward = Vec::Zero();
  double along_pelvis = -2;
  for (Eigen::Index t = 0; t < count; ++t) {
    if (!usable(t) || below(t) < lowest - 0.03) continue;
    std::vector<Vec> markers;
    for (int m : foot.markers) markers.push_back(marker_at(take, m, t));
    const Vec f = foot_forward(markers, clusters.centre(leg, side, t), frames.pelvis_axes[t].col(2));
    if (f.norm() < 0.05) continue;
    if (const double d = f.normalized().dot(frames.pelvis_axes[t].col(1)); d > along_pelvis)
      along_pelvis = d, forward = f, out.frame = t;
  }
  if (out.frame < 0) return out;
  if (along_pelvis < 0) forward = -forward;  // the leg's cluster stands off the ankle: the pelvis tells
  const Vec up = frames.pelvis_axes[out.frame].col(2);
  out.axes = frame_of(forward.normalized().cross(up), up);
  return out;
}

// The foot's turn from the reference frame t0 to each frame: the rotation that best carries its markers there
// (Kabsch), or with two markers, which fix the foot's long axis only, the turn of their frame about the
// pelvis's up. nullopt where the foot (or, with two markers, the pelvis) is unseen.
std::vector<std::optional<Eigen::Matrix3d>> foot_turns(const Take& take, const BodyFrames& frames,
                                                       const Cluster& foot, Eigen::Index t0) {
  const Vec c0 = foot.centre.row(t0).transpose();
  Eigen::Matrix3Xd reference(3, static_cast<Eigen::Index>(foot.markers.size()));
  for (std::size_t i = 0; i < foot.markers.size(); ++i)
    reference.col(static_cast<Eigen::Index>(i)) = marker_at(take, foot.markers[i], t0) - c0;
  auto two_marker_frame = [&](Eigen::Index t) {
    const Vec along = marker_at(take, foot.markers[1], t) - marker_at(take, foot.markers[0], t);
    return frame_of(along.cross(frames.pelvis_axes[t].col(2)), frames.pelvis_axes[t].col(2));
  };
  const Eigen::Matrix3d frame0 = two_marker_frame(t0);
  auto turn_at = [&](Eigen::Index t) -> std::optional<Eigen::Matrix3d> {
    if (!foot.valid[t]) return std::nullopt;
    if (foot.markers.size() == 2) {
      if (!frames.pelvis_ok[t]) return std::nullopt;
      const Eigen::Matrix3d r = two_marker_frame(t) * frame0.transpose();
      return r.allFinite() ? std::optional<Eigen::Matrix3d>(r) : std::nullopt;
    }
    const Vec c = foot.centre.row(t).transpose();
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < foot.markers.size(); ++i)
      h +=
          reference.col(static_cast<Eigen::Index>(i)) * (marker_at(take, foot.markers[i], t) - c).transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
    return Eigen::Matrix3d(svd.matrixV() * d * svd.matrixU().transpose());
  };
  std::vector<std::optional<Eigen::Matrix3d>> turns(take.positions.rows());
  for (Eigen::Index t = 0; t < take.positions.rows(); ++t) turns[t] = turn_at(t);
  return turns;
}

}  // namespace

void add_foot_landmarks(int side, bool ankle, const Take& take, const SegmentClusters& clusters,
                        const BodyFrames& frames, Landmarks& landmarks) {
  if (!clusters.has(kFoot, side)) return;
  const Cluster& foot = clusters.at(kFoot, side);
  if (foot.markers.size() < 2) return;
  const int leg = clusters.has(kShank, side) ? kShank : kThigh;
  if (!clusters.has(leg, side)) return;
  const FootReference reference = standing_frame(take, clusters, frames, foot, leg, side);
  if (reference.frame < 0) return;
  const std::string s = kSideLetters[side];
  const Vec foot_rest = rest_mean({side == kLeft ? "LANK" : "RANK", side == kLeft ? "LHEE" : "RHEE",
                                   side == kLeft ? "LTOE" : "RTOE", side == kLeft ? "LMT5" : "RMT5"});
  const std::vector<std::optional<Eigen::Matrix3d>> turns = foot_turns(take, frames, foot, reference.frame);
  for (const char* n : {"ANK", "HEE", "TOE", "MT5"}) {
    if (std::string(n) == "ANK" && !ankle) continue;
    const std::string name = s + n;
    const Vec offset = reference.axes * (rest(name.c_str()) - foot_rest);
    Landmark& l = landmarks.add(name, foot.labels + " (foot cluster)");
    for (Eigen::Index t = 0; t < landmarks.frames(); ++t) {
      if (!turns[t]) continue;
      l.position.row(t) = (foot.centre.row(t).transpose() + *turns[t] * offset).transpose();
      l.valid[t] = 1;
    }
  }
}

}  // namespace keypose::segment_clusters
