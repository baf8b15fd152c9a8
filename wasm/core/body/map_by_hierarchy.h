// Body keypoints from a skeleton's hierarchy and rest pose alone, for names that say nothing (or too little).
//
// rest: the joints' positions in one pose (#joints by 3, Z up), parents: each joint's parent (-1 a root).
// The two legs are the chains to the lowest two leaves whose branches part at one joint (the pelvis), each
// at least three joints long; the spine runs from the pelvis to the highest leaf off the legs; the arms are
// the two side branches off the spine that reach farthest. Along a leg or arm chain (joints closer than 1 %
// of the chain's length to the previous one merged), the two longest consecutive links are the thigh and
// shank (upper arm and forearm): hip, knee, ankle (shoulder, elbow, wrist) are their ends, and the next joint
// the toe (hand). On the spine, the neck is the joint above the one the arms leave from, the head the next
// one, the head top the highest leaf when it is further. Sides from the rest pose's lateral axis: forwards is
// the feet's heel-to-toe direction (when there are toes), right = forwards × up; without toes, +X is taken
// as left (a BVH character faces +Z before turning Z up), with a lower confidence.
// skip: joints not to use as chain joints (helpers, twist joints), may be empty.
// Confidence 0.5 per keypoint placed (0.3 when the sides rest on the +X guess).
#pragma once

#include <vector>

#include "core/body/humanoid_keypoints.h"
#include "core/types.h"

namespace keypose {

JointMapping map_by_hierarchy(const std::vector<int>& parents, const MatrixRX& rest,
                              const std::vector<bool>& skip = {});

}  // namespace keypose
