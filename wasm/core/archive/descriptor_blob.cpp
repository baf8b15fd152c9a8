#include "core/archive/descriptor_blob.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace keypose {

std::vector<std::uint8_t> encode_descriptor_blob(const PoseDescriptor& descriptor) {
  std::vector<std::uint8_t> out(kDescriptorBlobBytes);
  for (int i = 0; i < kPoseDescriptorSize; ++i) {
    const double scaled = std::clamp(std::round(descriptor[i] * kDescriptorBlobScale), -32767.0, 32767.0);
    const auto bits = static_cast<std::uint16_t>(static_cast<std::int16_t>(scaled));
    out[2 * i] = static_cast<std::uint8_t>(bits & 0xFF);
    out[2 * i + 1] = static_cast<std::uint8_t>(bits >> 8);
  }
  return out;
}

Result<PoseDescriptor> decode_descriptor_blob(ByteView blob) {
  if (blob.size != static_cast<std::size_t>(kDescriptorBlobBytes))
    return make_error(ErrorCode::kMalformedFile, "pose descriptor: " + std::to_string(blob.size) +
                                                     " bytes, expected " +
                                                     std::to_string(kDescriptorBlobBytes));
  PoseDescriptor out{};
  for (int i = 0; i < kPoseDescriptorSize; ++i) {
    const auto bits = static_cast<std::uint16_t>(blob.data[2 * i] | (blob.data[2 * i + 1] << 8));
    out[i] = static_cast<float>(static_cast<std::int16_t>(bits) / kDescriptorBlobScale);
  }
  return out;
}

}  // namespace keypose
