// Acclaim ASF (skeleton) + AMC (motion) reader, as used by the CMU motion capture database: joint positions
// as a Take.
//
// ASF: :units (mass, length, angle deg|rad), :root (order, axis, position, orientation), :bonedata (begin/end
// blocks with id, name, direction, length, axis <ax ay az> <order>, dof, limits), :hierarchy (begin, "parent
// child ...", end). AMC: header lines ("#" comments, ":FULLY-SPECIFIED", ":DEGREES" / ":RADIANS"), then per
// frame its number on a line and one line per bone: "<bone> <one value per dof>" ("root" takes the values
// named by :root order).
//
// Kinematics (the CMU convention): each bone has C = the rotation of its `axis` (angles applied in the given
// order, e.g. XYZ → Rz·Ry·Rx with column vectors) and M = the rotation of its AMC values (applied in the
// order of its dof line, the first innermost); its world rotation is R = R_parent · C · M · C⁻¹, and its tip
// is tip_parent + R · direction · length (direction in world rest coordinates). The root's position is the
// AMC translation (TX TY TZ), its rotation C_root · M_root · C_root⁻¹ with C_root from :root orientation.
// Joints are placed as a BVH converted from the ASF would place them: "root" at the root, each bone's name at
// its proximal end (its parent's tip: "lfemur" is the hip joint, "ltibia" the knee), and "<bone>_end" at the
// tip of each bone without children ("ltoes_end", "head_end", "lfingers_end", "lthumb_end").
//
// Unit: ASF ":units length L" means the file's lengths are in 1/L inches (CMU: length 0.45, so one unit is
// 0.0254 / 0.45 = 0.0564 m; checked on the data: the root stands 0.93–0.96 m above the floor and the tallest
// joints of a standing subject reach 1.55–1.65 m). source_unit is "in/<L>"; without :units, inches. Y up is
// turned to Z up by +90° about X, (x, y, z) → (x, −z, y).
#pragma once

#include <string>

#include "core/io/bytes.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct AsfAmcOptions {
  double fps = 120;  // AMC carries no frame rate; CMU captured at 120 Hz
};

// Returns a Take with
//   positions: #frames by 3·#joints (root, the bones in ASF :bonedata order, then the "_end" tips), metres, Z
//   up valid:     #frames by #joints, all 1 labels:    joint names (see above); subject: the ASF :name; fps:
//   options.fps; format "amc".
// Errors: kEmptyInput (an empty file, no frames), kMalformedFile ("ASF line N: ..." / "AMC line N: ...":
// unknown sections or keywords, bad numbers, an unknown bone, the wrong number of values, a bone in the
// hierarchy that :bonedata lacks, a cycle), kInvalidArgument (fps not positive), kTooLarge. A bone missing
// from an AMC frame keeps zero angles (told in warnings).
Result<Take> read_asf_amc(ByteView asf, ByteView amc, const AsfAmcOptions& options = {});

// The ASF a CMU AMC file belongs to by the database's naming: "05_02.amc" → "05.asf" (directories are kept:
// "data/60_12.amc" → "data/60.asf"). A name without "_" keeps its stem: "walk.amc" → "walk.asf".
std::string asf_name_for_amc(const std::string& amc_file_name);

}  // namespace keypose
