// The steps of landmarks_from_marker_clusters (see its header for the marker words and the placements): the
// numbered clusters found by their labels with their centres, the pelvis and trunk frames per frame, and
// the landmarks of the trunk and head, the limbs and the feet. landmarks_from_marker_clusters.cpp composes
// them in that order, which is the order of the landmarks in its result.
#pragma once

#include <initializer_list>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/types.h"

namespace keypose::segment_clusters {

using Vec = Eigen::Vector3d;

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

extern const char* const kSegmentNames[kSegments];  // "pelvis", "thorax", ...
extern const char* const kSideLetters[3];           // "", "L", "R"

// The cluster (segment, side) a label belongs to, or segment -1.
std::pair<int, int> cluster_of(const std::string& label);

struct Cluster {
  std::vector<int> markers;
  MatrixRX centre;  // #frames by 3
  std::vector<char> valid;
  std::string labels;  // "Skeleton_LThigh1, Skeleton_LThigh2"
};

// The take's clusters, by segment and side.
struct SegmentClusters {
  std::map<int, Cluster> by_key;  // key: 3·segment + side
  int markers = 0;                // cluster markers in all
  bool optitrack = false;         // labels "Skeleton…" (OptiTrack Arena/Motive)

  bool has(int segment, int side = kNone) const { return by_key.count(3 * segment + side) > 0; }
  const Cluster& at(int segment, int side = kNone) const { return by_key.at(3 * segment + side); }
  Vec centre(int segment, int side, Eigen::Index t) const {
    return at(segment, side).centre.row(t).transpose();
  }
  // The cluster exists and all its markers are seen in frame t.
  bool ok(int segment, int side, Eigen::Index t) const {
    return has(segment, side) && at(segment, side).valid[t];
  }
};

// The clusters of the take's labels, with their centres (the mean of their markers, valid where all are).
SegmentClusters find_segment_clusters(const Take& take);

Vec marker_at(const Take& take, int marker, Eigen::Index t);
// A body-model marker's rest position, and the mean of several.
Vec rest(const char* name);
Vec rest_mean(std::initializer_list<const char*> names);
// Axes x (right, made perpendicular to up), y = z × x (forwards), z (up), as columns.
Eigen::Matrix3d frame_of(const Vec& right, const Vec& up);

// The pelvis frame per frame (axes x right, y forwards, z up; not ok where the pelvis is unseen or its axes
// degenerate) and, with a thorax cluster, the trunk frame around the thorax centre moved onto the pelvis's
// mid-plane.
struct BodyFrames {
  std::vector<Eigen::Matrix3d> pelvis_axes;
  std::vector<char> pelvis_ok;
  std::vector<Vec> trunk_origin;
  std::vector<Eigen::Matrix3d> trunk_axes;
  std::vector<char> trunk_ok;
};
BodyFrames body_frames(const Take& take, const SegmentClusters& clusters);

// A landmark: its path (#frames by 3), validity per frame and the clusters it comes from.
struct Landmark {
  std::string name;
  MatrixRX position;
  std::vector<char> valid;
  std::string source;
};

class Landmarks {
 public:
  explicit Landmarks(Eigen::Index frames);
  // A new landmark, invalid in every frame. The reference stays valid (no reallocation).
  Landmark& add(const std::string& name, const std::string& source);
  Landmark& push(Landmark landmark);  // one built whole
  Landmark* find(const std::string& name);
  const std::vector<Landmark>& list() const { return list_; }
  Eigen::Index frames() const { return frames_; }

 private:
  Eigen::Index frames_;
  std::vector<Landmark> list_;
};

// LFWT, RFWT, LBWT, RBWT; with a thorax cluster C7, CLAV, STRN, T10; with a head cluster the four head
// markers.
void add_trunk_landmarks(const SegmentClusters& clusters, const BodyFrames& frames, Landmarks& landmarks);
// One side's shoulder, elbow, wrist (WRA and WRB), finger, thigh (left only), knee and ankle.
void add_limb_landmarks(int side, const SegmentClusters& clusters, const BodyFrames& frames,
                        Landmarks& landmarks);
// One side's heel, toe and fifth metatarsal (and the ankle when `ankle`) on a foot cluster of two or more.
void add_foot_landmarks(int side, bool ankle, const Take& take, const SegmentClusters& clusters,
                        const BodyFrames& frames, Landmarks& landmarks);

}  // namespace keypose::segment_clusters
