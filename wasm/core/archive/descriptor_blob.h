// A pose descriptor (pose_descriptor.h) as the archive stores it: 96 little-endian int16, value × 8192, so
// ±4 body heights at 1/8192 of a height (0.2 mm for a 1.7 m dancer, far below any capture's noise) in 192
// bytes, a quarter of the doubles. The browser decodes the same bytes (docs/archive-schema.md).
#pragma once

#include <cstdint>
#include <vector>

#include "core/archive/pose_descriptor.h"
#include "core/io/bytes.h"
#include "core/result.h"

namespace keypose {

constexpr double kDescriptorBlobScale = 8192;  // int16 units per body height
constexpr int kDescriptorBlobBytes = 2 * kPoseDescriptorSize;

// Values beyond ±4 body heights are clamped (none occurs in a human pose: the waist centre is inside the
// body).
std::vector<std::uint8_t> encode_descriptor_blob(const PoseDescriptor& descriptor);

// kMalformedFile when the blob is not kDescriptorBlobBytes long (saying how long it is).
Result<PoseDescriptor> decode_descriptor_blob(ByteView blob);

}  // namespace keypose
