// Maps a skeleton take (joint positions from BVH, ASF/AMC or skeleton JSON) onto the 33-marker body model:
// virtual markers placed at the joints or offset from them in the local frame of a body part.
//
// Which joints are the body's keypoints is map_humanoid_joints' business (names tokenised and matched to
// body-part synonyms, read along the hierarchy, the hierarchy alone where names say nothing, and the user's
// overrides in take.mapping_override); this file places the markers on them.
//
// Placement, per frame (offsets in metres, in the named frame: x to the performer's right, y forwards, z up):
//   pelvis frame: origin H = mid-hip joints, x from the left to the right hip, z towards the neck
//   (orthogonalised)
//     LFWT/RFWT = H + (∓0.12, 0.07, 0.08), LBWT/RBWT = H + (∓0.08, −0.12, 0.10)  (ASIS / PSIS around the hip
//     joints)
//   trunk frame: origin N = the neck joint (else mid-shoulders), z from H to N, x across the shoulders
//     C7 = N + (0, −0.07, 0.02), CLAV = N + (0, 0.07, −0.03), STRN = H + 0.63 (N − H) + 0.10 y, T10 = H +
//     0.54 (N − H) − 0.11 y; RSHO/LSHO = shoulder joint + 0.04 z
//   head frame: origin the head joint (the 23-joint set: mid of its two head points), z towards the head's
//   end
//     site when that is over 5 cm away (else the trunk's z), x the trunk's (or head_left → head_right)
//     LFHD/RFHD = (∓0.06, 0.09, 0.09), LBHD/RBHD = (∓0.06, −0.07, 0.06)
//   elbow marker at the elbow joint; WRA/WRB = wrist ± 0.03 across the forearm towards the thumb (the thumb
//     joint when it lies off the forearm's axis, else the trunk's forward direction: palms facing the
//     thighs); FIN = wrist + 0.08 along the hand (towards the hand/finger joint when over 2 cm away, else the
//     forearm)
//   knee and ankle markers at the joints; TOE at the toe joint (ball of the foot); HEE the heel joint, else
//     ankle − 0.06 along the foot − 0.04 along the shank; MT5 = ankle + 0.65 (toe − ankle) + 0.045 outwards;
//     LTHI = mid(left hip, left knee) + 0.06 outwards
// Every marker is virtual: `synthesized` is 1 for all 33 (said in warnings); `found` is 1 where the marker
// rests on the source's joints and 0 where a default stood in (no head joint: head markers above the neck; no
// toe joint: a toe 0.13 m ahead of and 0.05 m below the ankle). A frame in which a joint used is invalid
// (Take.valid 0) gets markers interpolated linearly between the nearest good frames, held at the ends; its
// share of the frames is filled_share (and told in warnings).
#pragma once

#include <string>
#include <vector>

#include "core/result.h"
#include "core/types.h"

namespace keypose {

// joints: #frames by 3·#joints, Z up, metres (take.parents: the hierarchy, when the file has one). Result
// positions: #frames by 3·33 in body-model order; mapping: each keypoint's joint and confidence, the rig.
// Errors: kUnsupportedFormat "no body joints recognised among: ..." (a few of the names), or "joint set
// partly recognised (rig): no <part> ..." when a hip, knee, ankle, shoulder, elbow or wrist is found neither
// by name nor by the hierarchy; kEmptyInput when there are no frames.
Result<BodyMotion> map_joints_to_body(const Take& joints);

// The rig the names belong to ("CMU ASF", "Mixamo", "Unity Humanoid", ..., "humanoid rig" when the names
// follow no known convention but give every limb), or "" when the limbs are not all found by name.
std::string joint_set_name(const std::vector<std::string>& labels);

}  // namespace keypose
