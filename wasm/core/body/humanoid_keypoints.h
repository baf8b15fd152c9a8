// The joints a humanoid rig is mapped by: the body parts the joint mapper looks for in any skeleton, and the
// mapping it finds (one joint per part, with how sure it is).
#pragma once

#include <array>
#include <string>

namespace keypose {

// Sided keypoints come in (left, right) pairs: the right one is the left one + 1.
enum Keypoint {
  kLHip,
  kRHip,
  kLKnee,
  kRKnee,
  kLAnkle,
  kRAnkle,
  kLShoulder,
  kRShoulder,
  kLElbow,
  kRElbow,
  kLWrist,
  kRWrist,
  kEssentialCount,  // the keypoints above must all be present
  kLToe = kEssentialCount,
  kRToe,
  kLHeel,
  kRHeel,
  kLHand,
  kRHand,
  kLThumb,
  kRThumb,
  kNeck,
  kHead,
  kHeadTop,
  kHeadLeft,
  kHeadRight,
  kKeypointCount
};

// "left hip", "right hip", ..., "head left", "head right": the names a mapping file uses.
const char* keypoint_name(int keypoint);

// The keypoint a name (as keypoint_name gives it) stands for, or -1.
int keypoint_from_name(const std::string& name);

// One joint column per keypoint (-1 when absent) and a confidence in [0, 1]: 1 for a name the user chose or
// a name that says the part and side, lower for a part placed by the hierarchy alone.
struct JointMapping {
  std::array<int, kKeypointCount> column;
  std::array<double, kKeypointCount> confidence;
  std::string rig;  // the naming convention recognised ("Mixamo", "Unity Humanoid", ...), "" when unknown
  int from_hierarchy = 0;  // how many keypoints only the hierarchy placed
  JointMapping() { column.fill(-1), confidence.fill(0); }
};

}  // namespace keypose
