#include "core/body/humanoid_keypoints.h"

namespace keypose {

namespace {

const char* const kKeypointNames[kKeypointCount] = {
    "left hip",    "right hip",     "left knee",      "right knee", "left ankle",
    "right ankle", "left shoulder", "right shoulder", "left elbow", "right elbow",
    "left wrist",  "right wrist",   "left toe",       "right toe",  "left heel",
    "right heel",  "left hand",     "right hand",     "left thumb", "right thumb",
    "neck",        "head",          "head top",       "head left",  "head right"};

}  // namespace

const char* keypoint_name(int keypoint) {
  return keypoint >= 0 && keypoint < kKeypointCount ? kKeypointNames[keypoint] : "";
}

int keypoint_from_name(const std::string& name) {
  for (int k = 0; k < kKeypointCount; ++k)
    if (name == kKeypointNames[k]) return k;
  return -1;
}

}  // namespace keypose
