// The waist, trunk and head landmarks of a cluster set: the body model's rest offsets carried by the pelvis,
// trunk and head frames.
#include "core/body/body_model.h"
#include "core/body/segment_clusters.h"

namespace keypose::segment_clusters {

void add_trunk_landmarks(const SegmentClusters& clusters, const BodyFrames& frames, Landmarks& landmarks) {
  const Eigen::Index count = landmarks.frames();
  const Vec waist_centre = body_model().rest_center();
  for (const char* n : {"LFWT", "RFWT", "LBWT", "RBWT"}) {
    Landmark& l = landmarks.add(n, clusters.at(kPelvis).labels + " (pelvis cluster)");
    for (Eigen::Index t = 0; t < count; ++t) {
      if (!frames.pelvis_ok[t]) continue;
      l.position.row(t) =
          (clusters.centre(kPelvis, kNone, t) + frames.pelvis_axes[t] * (rest(n) - waist_centre)).transpose();
      l.valid[t] = 1;
    }
  }
  if (clusters.has(kThorax)) {
    const auto names = {"C7", "CLAV", "STRN", "T10"};
    const Vec trunk_rest = rest_mean(names);
    std::vector<Landmark*> trunk;
    for (const char* n : names)
      trunk.push_back(&landmarks.add(n, clusters.at(kThorax).labels + " (thorax cluster)"));
    for (Eigen::Index t = 0; t < count; ++t) {
      if (!frames.trunk_ok[t]) continue;
      int i = 0;
      for (const char* n : names) {
        trunk[i]->position.row(t) =
            (frames.trunk_origin[t] + frames.trunk_axes[t] * (rest(n) - trunk_rest)).transpose();
        trunk[i++]->valid[t] = 1;
      }
    }
  }
  if (clusters.has(kHead)) {
    const auto names = {"LFHD", "RFHD", "LBHD", "RBHD"};
    const Vec head_rest = rest_mean(names);
    std::vector<Landmark*> head;
    for (const char* n : names)
      head.push_back(&landmarks.add(n, clusters.at(kHead).labels + " (head cluster)"));
    for (Eigen::Index t = 0; t < count; ++t) {
      if (!frames.pelvis_ok[t] || !clusters.ok(kHead, kNone, t)) continue;
      const Vec h = clusters.centre(kHead, kNone, t);
      const bool trunk = frames.trunk_ok[t];
      const Vec below = trunk ? frames.trunk_origin[t] : Vec(clusters.centre(kPelvis, kNone, t));
      const Eigen::Matrix3d axes =
          frame_of(trunk ? frames.trunk_axes[t].col(0) : frames.pelvis_axes[t].col(0), h - below);
      int i = 0;
      for (const char* n : names) {
        head[i]->position.row(t) = (h + axes * (rest(n) - head_rest)).transpose();
        head[i++]->valid[t] = 1;
      }
    }
  }
}

}  // namespace keypose::segment_clusters
