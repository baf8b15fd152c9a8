// A user's fix of a rig's body mapping, as the app exports it and `--mapping FILE` reads it:
//   {"format": "keypose-mapping", "signature": "...", "parts": {"left elbow": "qx_17", ...}, "scale": 0.01}
// parts: keypoint names of humanoid_keypoints.h → the file's joint labels, or body-model marker names
// ("LFWT") → the file's marker labels (unlabelled markers assigned by hand); scale (optional, > 0) replaces
// the size found from the rig's proportions; signature (optional) is the app's key for the rig's joint names.
#pragma once

#include "core/io/bytes.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

// Errors: kMalformedFile (not JSON, parts not an object of strings, a bad scale), kInvalidArgument (a part
// name that is no keypoint, named in the message).
Result<MappingOverride> read_mapping_json(ByteView bytes);

}  // namespace keypose
