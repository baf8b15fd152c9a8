// The pelvis and trunk frames of a cluster set, per frame: what every landmark is placed in.
#include <cmath>

#include "core/body/segment_clusters.h"

namespace keypose::segment_clusters {

namespace {

// The limbs' left→right axis in frame t: the sum over the limb clusters seen on both sides (zero when none).
Vec lateral(const SegmentClusters& clusters, Eigen::Index t) {
  Vec sum = Vec::Zero();
  for (int s = kFirstSided; s < kSegments; ++s)
    if (clusters.ok(s, kLeft, t) && clusters.ok(s, kRight, t))
      sum += clusters.centre(s, kRight, t) - clusters.centre(s, kLeft, t);
  return sum;
}

// The pelvis markers clearly on the left and on the right (a front or back one is neither), read over the
// whole take along the limbs' left→right axis: the pelvis cluster is rigid, so a marker stays on its side.
void pelvis_sides(const Take& take, const SegmentClusters& clusters, std::vector<int>& left,
                  std::vector<int>& right) {
  const Cluster& pelvis = clusters.at(kPelvis);
  std::vector<double> side_score(pelvis.markers.size(), 0.0);
  for (Eigen::Index t = 0; t < take.positions.rows(); ++t) {
    const Vec across = lateral(clusters, t);
    if (!pelvis.valid[t] || across.norm() < 1e-6) continue;
    for (std::size_t i = 0; i < pelvis.markers.size(); ++i)
      side_score[i] += (take.positions.block<1, 3>(t, 3 * pelvis.markers[i]).transpose().cast<double>() -
                        clusters.centre(kPelvis, kNone, t))
                           .dot(across.normalized());
  }
  double widest = 0;
  for (double s : side_score) widest = std::max(widest, std::abs(s));
  for (std::size_t i = 0; i < side_score.size(); ++i) {
    if (side_score[i] < -0.3 * widest) left.push_back(pelvis.markers[i]);
    if (side_score[i] > 0.3 * widest) right.push_back(pelvis.markers[i]);
  }
}

Vec mean_of(const Take& take, const std::vector<int>& markers, Eigen::Index t) {
  Vec sum = Vec::Zero();
  for (int m : markers) sum += take.positions.block<1, 3>(t, 3 * m).transpose().cast<double>();
  return Vec(sum / static_cast<double>(markers.size()));
}

// x from the pelvis cluster's left markers to its right ones (else the limbs' axis); z towards the thorax,
// else the head, else away from the legs.
void pelvis_frames(const Take& take, const SegmentClusters& clusters, BodyFrames& out) {
  std::vector<int> left_markers, right_markers;
  pelvis_sides(take, clusters, left_markers, right_markers);
  const Cluster& pelvis = clusters.at(kPelvis);
  for (Eigen::Index t = 0; t < take.positions.rows(); ++t) {
    if (!pelvis.valid[t]) continue;
    const Vec p = clusters.centre(kPelvis, kNone, t);
    Vec right = !left_markers.empty() && !right_markers.empty()
                    ? Vec(mean_of(take, right_markers, t) - mean_of(take, left_markers, t))
                    : lateral(clusters, t);
    Vec up = Vec::Zero();
    if (clusters.ok(kThorax, kNone, t))
      up = clusters.centre(kThorax, kNone, t) - p;
    else if (clusters.ok(kHead, kNone, t))
      up = clusters.centre(kHead, kNone, t) - p;
    else
      for (int s : {kThigh, kShank, kFoot})
        for (int side : {kLeft, kRight})
          if (clusters.ok(s, side, t)) up += p - clusters.centre(s, side, t);
    if (right.norm() < 1e-6 || up.norm() < 1e-6) continue;
    out.pelvis_axes[t] = frame_of(right, up);
    out.pelvis_ok[t] = out.pelvis_axes[t].allFinite();  // not when the left→right axis points up
  }
}

// z from the pelvis centre to the thorax centre moved onto the pelvis's mid-plane, x across the shoulder
// clusters (else the pelvis's).
void trunk_frames(const SegmentClusters& clusters, BodyFrames& out) {
  if (!clusters.has(kThorax)) return;
  for (Eigen::Index t = 0; t < static_cast<Eigen::Index>(out.pelvis_ok.size()); ++t) {
    if (!out.pelvis_ok[t] || !clusters.ok(kThorax, kNone, t)) continue;
    const Vec p = clusters.centre(kPelvis, kNone, t), forward = out.pelvis_axes[t].col(1);
    Vec thorax = clusters.centre(kThorax, kNone, t);
    thorax -= (thorax - p).dot(forward) * forward;  // a cluster on the chest or the back: onto the mid-line
    const bool shoulders = clusters.ok(kShoulder, kLeft, t) && clusters.ok(kShoulder, kRight, t);
    const Vec right = shoulders
                          ? Vec(clusters.centre(kShoulder, kRight, t) - clusters.centre(kShoulder, kLeft, t))
                          : Vec(out.pelvis_axes[t].col(0));
    out.trunk_axes[t] = frame_of(right, thorax - p);
    if (!out.trunk_axes[t].allFinite()) out.trunk_axes[t] = out.pelvis_axes[t];
    out.trunk_origin[t] = thorax;
    out.trunk_ok[t] = 1;
  }
}

}  // namespace

BodyFrames body_frames(const Take& take, const SegmentClusters& clusters) {
  const Eigen::Index frames = take.positions.rows();
  BodyFrames out;
  out.pelvis_axes.assign(frames, Eigen::Matrix3d::Identity());
  out.pelvis_ok.assign(frames, 0);
  out.trunk_origin.assign(frames, Vec::Zero());
  out.trunk_axes.assign(frames, Eigen::Matrix3d::Identity());
  out.trunk_ok.assign(frames, 0);
  pelvis_frames(take, clusters, out);
  trunk_frames(clusters, out);
  return out;
}

}  // namespace keypose::segment_clusters
