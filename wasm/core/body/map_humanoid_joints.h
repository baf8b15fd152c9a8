// Recognises a humanoid rig: which of its joints are the body's keypoints, from the names' words
// (tokenize_joint_name, match_body_part) read along the hierarchy, and from the hierarchy alone
// (map_by_hierarchy) for the keypoints the names leave out.
//
// With a hierarchy, each limb is anchored on its middle joint, whose names are the least ambiguous (knee:
// shin/calf/leg/lowerleg/knee; elbow: forearm/lowerarm/elbow): the hip (shoulder) is the nearest ancestor
// that is neither skipped nor at the same place, so "LeftShoulder" is the upper arm in an Xsens or ZED rig
// (collar above it) and the clavicle in Mixamo or Unity (LeftArm/LeftUpperArm below it); the ankle (wrist) is
// the nearest descendant named ankle, else foot (wrist, else hand), else the child leading to the most
// joints; the toe and the hand are the next joint the same way (a named toe or finger first, an end site
// last). Without a hierarchy (joint JSON), the best name per part: thigh/upleg; upper arm, else shoulder.
// Candidates of one part: joints before end sites, shallower before deeper, lower numbers first.
// overrides (keypoint name → label, a user's fix) win over both; a name or label not found is warned about.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/body/humanoid_keypoints.h"
#include "core/types.h"

namespace keypose {

// labels: #joints; parents: #joints or empty; rest: one pose, 1 by 3·#joints (metres, Z up) for the
// hierarchy's fallback (may be empty when there is no hierarchy).
JointMapping map_humanoid_joints(const std::vector<std::string>& labels, const std::vector<int>& parents,
                                 const MatrixRX& rest,
                                 const std::vector<std::pair<std::string, std::string>>& overrides = {},
                                 std::vector<std::string>* warnings = nullptr);

}  // namespace keypose
