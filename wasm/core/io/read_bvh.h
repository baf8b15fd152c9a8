// BVH reader (Biovision hierarchy): the world positions of a skeleton's joints as a Take.
//
// HIERARCHY: ROOT / JOINT / End Site blocks with OFFSET and CHANNELS (any subset of X/Y/Z position and
// rotation, in any order, per joint: CMU-derived files change the rotation order from joint to joint;
// Bandai-Namco files carry position channels on every joint). Several ROOTs are allowed. MOTION: "Frames:",
// "Frame Time:", then one line of values per frame.
//
// Kinematics (the convention of Biovision, three.js and Blender): a joint's local translation is its OFFSET,
// with each position channel replacing that component; its local rotation is the product of the rotation
// channels in the order listed, the first outermost (CHANNELS ... Zrotation Xrotation Yrotation → R =
// Rz·Rx·Ry, column vectors); world = parent world · (translation, rotation). An End Site is a joint named
// "<parent>_end".
//
// Up axis: BVH is Y up by convention (options.up_axis). Y-up files are turned to Z up by +90° about X,
// (x, y, z) → (x, −z, y): a proper rotation, so left and right are kept.
// Unit: BVH has none. Unless options.unit names one, it is guessed from the skeleton's height: the median
// over frames of the vertical extent of all joints (ankle or toe joint to head joint, about 1.45 m for an
// adult: joints stop short of the crown and the sole), in file units, is read under each of m, cm, mm, in and
// in/0.45 (the Acclaim/CMU unit, 1/0.45 inch, kept by CMU-retargeted BVH such as the Xia set); the unit that
// makes it closest to 1.45 m on a log scale wins: an extent below 6.1 → m, 6.1–38 → in/0.45, 38–91 → in,
// 91–458 → cm, above → mm. (A child under 0.9 m in cm would be read as inches: pass options.unit then.)
// Recorded in source_unit and told in warnings.
#pragma once

#include <string>

#include "core/io/bytes.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct BvhOptions {
  std::string unit = "auto";  // "auto", "m", "cm", "mm", "in", "in/0.45"
  char up_axis = 'y';         // the file's up axis: 'y' (BVH convention) or 'z'
};

// Returns a Take with
//   positions: #frames by 3·#joints (joints and End Sites in file order), metres, Z up
//   valid:     #frames by #joints, all 1
//   labels:    joint names; End Sites as "<parent>_end"
//   fps = 1 / Frame Time; format "bvh"; source_unit (see above); source_up_axis.
// Errors (messages "BVH line N: ..."): kEmptyInput (no bytes, no frames), kUnsupportedFormat (no HIERARCHY),
// kMalformedFile (bad structure, a frame with the wrong number of values, a value that is not a finite
// number, fewer frame lines than "Frames:" declares), kInvalidArgument (bad options), kTooLarge.
Result<Take> read_bvh(ByteView bytes, const BvhOptions& options = {});

// Cheap content check for format detection: the first word is HIERARCHY.
bool looks_like_bvh(ByteView bytes);

}  // namespace keypose
