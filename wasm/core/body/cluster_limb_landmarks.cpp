// The limb landmarks of a cluster set, one side at a time: points a share of the way from one cluster centre
// to another (the joints between clusters are estimated, not measured).
#include "core/body/segment_clusters.h"

namespace keypose::segment_clusters {

namespace {

// Without a shank cluster the knee is this share of the way from the thigh cluster's centre to the foot's
// (the rest pose's thigh marker, knee and mid-foot heights: (0.76 − 0.52) / (0.76 − 0.045)).
constexpr double kKneeWithoutShank = 0.34;

// A landmark `fraction` of the way from one cluster's centre to another's (0: the first's centre).
void between(const SegmentClusters& clusters, Landmarks& landmarks, const std::string& name, int side,
             int from, int to, double fraction) {
  if (!clusters.has(from, side) || !clusters.has(to, side)) return;
  const std::string source =
      fraction == 0 ? clusters.at(from, side).labels + " (" + kSegmentNames[from] + " cluster)"
                    : std::string(kSegmentNames[from]) + " → " + kSegmentNames[to] + " clusters, " +
                          std::to_string(static_cast<int>(100 * fraction)) + " %";
  Landmark& l = landmarks.add(kSideLetters[side] + name, source);
  for (Eigen::Index t = 0; t < landmarks.frames(); ++t) {
    if (!clusters.ok(from, side, t) || !clusters.ok(to, side, t)) continue;
    l.position.row(t) =
        ((1 - fraction) * clusters.centre(from, side, t) + fraction * clusters.centre(to, side, t))
            .transpose();
    l.valid[t] = 1;
  }
}

// Without a shoulder cluster the shoulders ride on the thorax cluster, by their rest offsets in its frame.
void shoulder_on_thorax(const SegmentClusters& clusters, const BodyFrames& frames, Landmarks& landmarks,
                        int side) {
  const std::string name = std::string(kSideLetters[side]) + "SHO";
  const Vec trunk_rest = rest_mean({"C7", "CLAV", "STRN", "T10"});
  Landmark& l = landmarks.add(name, clusters.at(kThorax).labels + " (thorax cluster)");
  for (Eigen::Index t = 0; t < landmarks.frames(); ++t) {
    if (!frames.trunk_ok[t]) continue;
    l.position.row(t) =
        (frames.trunk_origin[t] + frames.trunk_axes[t] * (rest(name.c_str()) - trunk_rest)).transpose();
    l.valid[t] = 1;
  }
}

// WRB is WRA again; FIN 0.08 m beyond the wrist along elbow → wrist.
void wrist_and_finger(const std::string& s, Landmarks& landmarks) {
  Landmark* wrist = landmarks.find(s + "WRA");
  if (!wrist) return;
  Landmark copy = *wrist;
  copy.name = s + "WRB";
  landmarks.push(std::move(copy));
  Landmark* elbow = landmarks.find(s + "ELB");
  if (!elbow) return;
  const Eigen::Index frames = landmarks.frames();
  Landmark fin{s + "FIN", MatrixRX::Zero(frames, 3), std::vector<char>(frames, 0),
               "0.08 m beyond the wrist along the forearm"};
  wrist = landmarks.find(s + "WRA");
  for (Eigen::Index t = 0; t < frames; ++t) {
    if (!wrist->valid[t] || !elbow->valid[t]) continue;
    const Vec w = wrist->position.row(t).transpose(), e = elbow->position.row(t).transpose();
    fin.position.row(t) = (w + 0.08 * (w - e).normalized()).transpose();
    fin.valid[t] = 1;
  }
  landmarks.push(std::move(fin));
}

}  // namespace

void add_limb_landmarks(int side, const SegmentClusters& clusters, const BodyFrames& frames,
                        Landmarks& landmarks) {
  auto has = [&](int segment, int s = kNone) { return clusters.has(segment, s); };
  if (has(kShoulder, side))
    between(clusters, landmarks, "SHO", side, kShoulder, kShoulder, 0);
  else if (has(kThorax) && (has(kUpperArm, side) || has(kHand, side)))
    shoulder_on_thorax(clusters, frames, landmarks, side);
  if (has(kForearm, side))
    between(clusters, landmarks, "ELB", side, kUpperArm, kForearm, 0.5);
  else
    between(clusters, landmarks, "ELB", side, kUpperArm, kHand, 0.25);
  if (has(kForearm, side))
    between(clusters, landmarks, "WRA", side, kForearm, kHand, 0.5);
  else
    between(clusters, landmarks, "WRA", side, kHand, kHand, 0);
  wrist_and_finger(kSideLetters[side], landmarks);
  if (side == kLeft) between(clusters, landmarks, "THI", side, kThigh, kThigh, 0);
  if (has(kShank, side)) {
    between(clusters, landmarks, "KNE", side, kThigh, kShank, 0.5);
    between(clusters, landmarks, "ANK", side, kShank, kFoot, 0.75);
  } else {
    between(clusters, landmarks, "KNE", side, kThigh, kFoot, kKneeWithoutShank);
  }
}

}  // namespace keypose::segment_clusters
