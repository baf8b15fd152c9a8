// Composes the steps of core/body/segment_clusters.h: the clusters, the body frames, then the landmarks of
// the trunk and head, and per side of the limbs and the foot (their order is the result's).
#include "core/body/landmarks_from_marker_clusters.h"

#include "core/body/segment_clusters.h"

namespace keypose {

namespace {

using namespace segment_clusters;

// A left/right pair of limb clusters: what tells a cluster set from stray numbered labels.
bool has_limb_pair(const SegmentClusters& clusters) {
  bool pair = false;
  for (int s = kFirstSided; s < kSegments; ++s) pair |= clusters.has(s, kLeft) && clusters.has(s, kRight);
  return pair;
}

ClusterLandmarks result(const Take& take, const SegmentClusters& clusters, const Landmarks& landmarks) {
  ClusterLandmarks out;
  out.set = clusters.optitrack ? "OptiTrack Skeleton clusters" : "segment marker clusters";
  out.note =
      "marker clusters (" + std::to_string(clusters.by_key.size()) +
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
  const Eigen::Index frames = take.positions.rows();
  const std::vector<Landmark>& list = landmarks.list();
  lt.positions.resize(frames, 3 * static_cast<Eigen::Index>(list.size()));
  lt.valid.resize(frames, static_cast<Eigen::Index>(list.size()));
  for (std::size_t i = 0; i < list.size(); ++i) {
    lt.labels.push_back(list[i].name);
    out.sources.push_back(list[i].source);
    lt.positions.middleCols(3 * i, 3) = list[i].position.cast<float>();
    for (Eigen::Index t = 0; t < frames; ++t) lt.valid(t, i) = list[i].valid[t];
  }
  return out;
}

}  // namespace

Result<ClusterLandmarks> landmarks_from_marker_clusters(const Take& take) {
  const SegmentClusters clusters = find_segment_clusters(take);
  if (clusters.markers < 4 || !has_limb_pair(clusters))
    return make_error(ErrorCode::kUnsupportedFormat, "the labels are not a set of numbered segment clusters");
  if (!clusters.has(kPelvis))
    return make_error(
        ErrorCode::kNotEnoughData,
        "segment marker clusters without a pelvis cluster (HIP1…, PV1…): the body frame needs it");

  const BodyFrames frames = body_frames(take, clusters);
  Landmarks landmarks(take.positions.rows());
  add_trunk_landmarks(clusters, frames, landmarks);
  for (int side : {kLeft, kRight}) {
    add_limb_landmarks(side, clusters, frames, landmarks);
    add_foot_landmarks(side, !clusters.has(kShank, side), take, clusters, frames, landmarks);
  }
  return result(take, clusters, landmarks);
}

}  // namespace keypose
