// Maps a marker take (Vicon names, with or without a "subject:" prefix, the 41-marker CMU/HDM05 superset)
// onto the 33-marker body model.
#pragma once

#include "core/result.h"
#include "core/types.h"

namespace keypose {

// The body marker a file label names, or -1: matches the name after the last ':' case-insensitively.
int body_marker_for_label(const std::string& label);

// How many of the 33 body markers a take's labels name.
int count_body_markers(const std::vector<std::string>& labels);

// take: #frames by 3·#markers. Returns #frames by 3·33 in body-model order; a body marker the take lacks is
// synthesised from its parent by the rest-pose offset, turned with the body frame (marked in `synthesized`).
// Samples invalid in the take stay invalid in `valid` (#frames by 33) for the gap filler.
// Marker names of Plug-in Gait, ISB/CAST and OptiTrack sets are read as the body model's
// (marker_set_aliases.h); take.mapping_override.parts naming body markers ("LFWT" → "Channel101") come
// first (unlabelled markers assigned by hand); SACR stands for both back waist markers when they are absent.
// A partial set maps what it has: without C7 or CLAV they are placed from the other, or (neither: a
// lower-body set) from the pelvis by the rest pose, said in mapping.analyses_unavailable; mapping names the
// set, each body marker's label and the markers missing.
// Fails with kNotEnoughData when the four waist markers that define the body frame are missing.
struct MappedMarkers {
  BodyMotion motion;
  ValidityRX valid;  // #frames by 33
};
Result<MappedMarkers> map_markers_to_body(const Take& take);

}  // namespace keypose
