// Skeleton JSON reader: joint positions stored as JSON, in two layouts.
//
// (1) The music-to-dance ("Dance with Melody", Tang et al. 2018) layout:
//       {"length": N, "center": [[x,y,z] × N], "skeletons": [[[x,y,z] × 23] × N]}
//     skeletons are root-relative, in centimetres, Y up; center is the root trajectory, so a joint's position
//     is skeleton + center (checked on the data: the lowest foot point of a take then lies within 10 cm of y
//     = 0, and the head points stand 1.6–1.7 m high). No frame rate in the file: fps_default (the dataset's
//     25). The 23 joints (index map of the dataset's drawing code; sides and the foot points checked against
//     the data: the toe points lie ahead of the heel points, knees bend forwards, and with that facing
//     direction joints 3–11 are on the performer's right):
//        0 head_right   1 head_left   2 spine
//        3 right_shoulder  4 right_elbow  5 right_wrist  6 right_hand
//        7 right_hip  8 right_knee  9 right_ankle  10 right_heel  11 right_toe
//       12 left_shoulder  13 left_elbow  14 left_wrist  15 left_hand
//       16 left_hip  17 left_knee  18 left_ankle  19 left_heel  20 left_toe
//       21 left_hand_extra  22 right_hand_extra   (points added to the hands for the demo)
//     Frames whose length disagrees with "length" are read as they are (told in warnings).
// (2) Our own generic layout:
//       {"format": "keypose-joints", "fps": 120, "unit": "m", "up": "z", "subject": "optional name",
//        "names": ["hips", "lknee", ...], "frames": [[x,y,z, x,y,z, ...], ...],
//        "parents": [-1, 0, ...] (optional: each joint's parent index, -1 for a root)}
//     unit: "m", "cm", "mm" or "in"; up: "z" or "y" (Y up is turned to Z up by +90° about X: (x,y,z) →
//     (x,−z,y)); each frame holds 3·#names numbers; null for a coordinate marks that joint's sample invalid
//     (positions 0). fps is required unless fps_default is positive.
#pragma once

#include "core/io/bytes.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

// Returns a Take with positions #frames by 3·#joints (metres, Z up), valid #frames by #joints, labels the
// joint names, fps, format "skeleton-json" (layout 1) or "keypose-joints" (layout 2), source_unit,
// source_up_axis. Errors: kEmptyInput (no bytes, no frames or no joints), kUnsupportedFormat (JSON of neither
// layout), kMalformedFile (not JSON; wrong shapes or types, with the frame and joint: "skeleton JSON:
// skeletons[12][3] has 2 numbers, expected 3"), kInvalidArgument (no frame rate), kTooLarge.
Result<Take> read_skeleton_json(ByteView bytes, double fps_default = 25);

// The 23 joint names of layout (1), in file order.
const std::vector<std::string>& dance_skeleton_joint_names();

}  // namespace keypose
