#include "core/io/write_wav.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace keypose {
namespace {

std::uint32_t u32(const std::vector<std::uint8_t>& b, size_t at) {
  return b[at] | (b[at + 1] << 8) | (b[at + 2] << 16) | (static_cast<std::uint32_t>(b[at + 3]) << 24);
}
std::uint16_t u16(const std::vector<std::uint8_t>& b, size_t at) {
  return b[at] | (b[at + 1] << 8);
}
std::string tag(const std::vector<std::uint8_t>& b, size_t at) {
  return std::string(b.begin() + at, b.begin() + at + 4);
}

TEST(WriteWav, HeaderIsCanonical16BitMonoPcm) {
  AudioSignal a;
  a.sample_rate = 44100;
  a.samples = {0.0f, 1.0f, -1.0f, 0.5f, 2.0f, std::nanf(""), -0.25f};
  const auto b = write_wav(a);
  ASSERT_EQ(b.size(), 44u + 2 * 7);
  EXPECT_EQ(tag(b, 0), "RIFF");
  EXPECT_EQ(u32(b, 4), 36u + 14);
  EXPECT_EQ(tag(b, 8), "WAVE");
  EXPECT_EQ(tag(b, 12), "fmt ");
  EXPECT_EQ(u32(b, 16), 16u);
  EXPECT_EQ(u16(b, 20), 1);  // PCM
  EXPECT_EQ(u16(b, 22), 1);  // mono
  EXPECT_EQ(u32(b, 24), 44100u);
  EXPECT_EQ(u32(b, 28), 88200u);
  EXPECT_EQ(u16(b, 32), 2);
  EXPECT_EQ(u16(b, 34), 16);
  EXPECT_EQ(tag(b, 36), "data");
  EXPECT_EQ(u32(b, 40), 14u);
}

TEST(WriteWav, SamplesAreScaledClippedAndLittleEndian) {
  AudioSignal a;
  a.sample_rate = 22050;
  a.samples = {0.0f, 1.0f, -1.0f, 0.5f, 2.0f, std::nanf(""), -0.25f};
  const auto b = write_wav(a);
  auto sample = [&](int i) { return static_cast<std::int16_t>(u16(b, 44 + 2 * i)); };
  EXPECT_EQ(sample(0), 0);
  EXPECT_EQ(sample(1), 32767);
  EXPECT_EQ(sample(2), -32767);
  EXPECT_EQ(sample(3), 16384);  // 16383.5 rounds away from zero
  EXPECT_EQ(sample(4), 32767);  // clipped
  EXPECT_EQ(sample(5), 0);      // NaN
  EXPECT_EQ(sample(6), -8192);
  EXPECT_EQ(b[44 + 2], 0xFF);  // 32767 = 0x7FFF, low byte first
  EXPECT_EQ(b[44 + 3], 0x7F);
  EXPECT_EQ(u32(b, 24), 22050u);
}

TEST(WriteWav, EmptySignalIsAValidEmptyFile) {
  AudioSignal a;
  a.sample_rate = 48000;
  const auto b = write_wav(a);
  ASSERT_EQ(b.size(), 44u);
  EXPECT_EQ(u32(b, 4), 36u);
  EXPECT_EQ(u32(b, 40), 0u);
}

}  // namespace
}  // namespace keypose
