#include "core/archive/descriptor_blob.h"

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(DescriptorBlob, RoundTripsWithinHalfAQuantumAndTakes192Bytes) {
  PoseDescriptor d{};
  for (int i = 0; i < kPoseDescriptorSize; ++i) d[i] = static_cast<float>(0.013 * i - 0.6);
  const auto blob = encode_descriptor_blob(d);
  EXPECT_EQ(blob.size(), 192u);
  auto back = decode_descriptor_blob(blob);
  ASSERT_TRUE(back.ok());
  for (int i = 0; i < kPoseDescriptorSize; ++i)
    EXPECT_NEAR((*back)[i], d[i], 0.5 / kDescriptorBlobScale + 1e-7);
}

TEST(DescriptorBlob, IsLittleEndianInt16) {
  PoseDescriptor d{};
  d[0] = 1.0f;   // 8192 = 0x2000
  d[1] = -1.0f;  // -8192 = 0xE000
  const auto blob = encode_descriptor_blob(d);
  EXPECT_EQ(blob[0], 0x00);
  EXPECT_EQ(blob[1], 0x20);
  EXPECT_EQ(blob[2], 0x00);
  EXPECT_EQ(blob[3], 0xE0);
}

TEST(DescriptorBlob, ClampsBeyondFourBodyHeights) {
  PoseDescriptor d{};
  d[5] = 10.0f;
  auto back = decode_descriptor_blob(encode_descriptor_blob(d));
  ASSERT_TRUE(back.ok());
  EXPECT_NEAR((*back)[5], 32767 / kDescriptorBlobScale, 1e-6);
}

TEST(DescriptorBlob, ABlobOfAnotherLengthIsAMalformedFileSayingItsLength) {
  const std::vector<std::uint8_t> short_blob(100, 0);
  auto back = decode_descriptor_blob(short_blob);
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.error().code, ErrorCode::kMalformedFile);
  EXPECT_NE(back.error().message.find("100 bytes, expected 192"), std::string::npos) << back.error().message;
}

}  // namespace
}  // namespace keypose
