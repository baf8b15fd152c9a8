// A pose as a small vector that poses of any take can be compared by (the archive's pose index, issue 23):
// one frame of a BodyMotion → 32 body markers × (x, y, z), normalised so that two dancers in the same pose
// anywhere on the floor, facing anywhere, of any height, give nearly the same vector.
//
// Normalisation (a decision; the method normalises for its eigen space differently, lowdim/normalize_motion):
// - Position: the waist centre (the mean of the four waist markers, the body model's centre) is removed, all
//   three coordinates, so neither the place on the floor nor the pelvis height counts; a crouch still shows,
//   since the feet come up towards the pelvis.
// - Facing: turned about the vertical only, so that the pelvis faces +Y (its front direction taken from the
//   front minus the back waist markers and from the left-to-right hip axis, both flattened onto the floor).
//   Not the full body frame (body/body_frame), which also takes out the trunk's lean: a bow and an upright
//   stance with the same limbs would then match, and a thumbnail drawn from the descriptor would stand every
//   pose upright. Gravity stays the reference, as a viewer sees the dance.
// - Body size: divided by the take's standing height (BodyMapping::height_m, estimated by
//   body/fit_upright_and_scale from the median lengths of shanks, thighs and trunk over the take), one number
//   per take, so a pose is not inflated or shrunk by itself (a per-frame measure such as the pose's extent
//   would make a crouch the size of a stretch). Units: body heights.
// Axes of the result: x the performer's right, y the pelvis's front, z up (body/body_frame's convention).
// LTHI is left out: the body model has no right counterpart for it, so it could not be mirrored, and it
// carries no mass (shared/body-model.json).
#pragma once

#include <array>

#include "core/types.h"

namespace keypose {

constexpr int kPoseDescriptorMarkers = 32;
constexpr int kPoseDescriptorSize = 3 * kPoseDescriptorMarkers;
using PoseDescriptor = std::array<float, kPoseDescriptorSize>;  // x, y, z per descriptor marker, body heights

// The body-model marker index of each descriptor slot (body-model order, LTHI skipped).
const std::array<int, kPoseDescriptorMarkers>& pose_descriptor_markers();
// The descriptor slot of each slot's left/right counterpart (by the body model's names: L… ↔ R…; the
// midline markers C7, T10, CLAV and STRN are their own).
const std::array<int, kPoseDescriptorMarkers>& pose_descriptor_mirror_slots();

// The size that pose_descriptor divides by: motion.mapping.height_m, or 1.75 m (the rest pose's) when the
// mapping has none.
double pose_descriptor_body_height(const BodyMotion& motion);

// motion.positions: #frames by 3·33; frame in [0, #frames) (asserted); body_height_m > 0. A frame whose
// waist markers coincide keeps its global facing. Non-finite coordinates become 0.
PoseDescriptor pose_descriptor(const BodyMotion& motion, int frame, double body_height_m);

// The left/right mirror image of a descriptor: each slot takes its counterpart's position with x negated
// (a reflection in the body's sagittal plane), so a pose and its mirror image match.
PoseDescriptor mirror_pose_descriptor(const PoseDescriptor& descriptor);

}  // namespace keypose
