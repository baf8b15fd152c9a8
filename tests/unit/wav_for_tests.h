// A minimal RIFF/WAVE reader for tests (PCM 16/24/32-bit and 32-bit float, any channel count, mixed to
// mono): the test support library does not link libsndfile, and the CLI's reader is not in the core.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/types.h"

namespace keypose::testing {

// Empty samples (and sample_rate 0) when the bytes are not a WAVE file this reader understands.
inline AudioSignal decode_wav_for_tests(const std::vector<std::uint8_t>& bytes) {
  AudioSignal audio;
  auto u16 = [&](size_t at) { return static_cast<unsigned>(bytes[at] | bytes[at + 1] << 8); };
  auto u32 = [&](size_t at) { return static_cast<std::uint32_t>(u16(at) | u16(at + 2) << 16); };
  if (bytes.size() < 12 || std::memcmp(bytes.data(), "RIFF", 4) != 0 ||
      std::memcmp(bytes.data() + 8, "WAVE", 4) != 0)
    return audio;
  unsigned format = 0, channels = 0, bits = 0;
  double rate = 0;
  size_t at = 12;
  while (at + 8 <= bytes.size()) {
    const std::uint32_t size = u32(at + 4);
    const size_t body = at + 8;
    if (std::memcmp(bytes.data() + at, "fmt ", 4) == 0 && size >= 16 && body + 16 <= bytes.size()) {
      format = u16(body);
      channels = u16(body + 2);
      rate = u32(body + 4);
      bits = u16(body + 14);
      if (format == 0xFFFE && size >= 26) format = u16(body + 24);  // WAVE_FORMAT_EXTENSIBLE: sub-format
    } else if (std::memcmp(bytes.data() + at, "data", 4) == 0 && channels > 0 && bits % 8 == 0 && bits > 0) {
      const size_t width = bits / 8;
      const size_t end = std::min(bytes.size(), body + size);
      const size_t frames = (end - body) / (width * channels);
      audio.samples.resize(frames);
      for (size_t i = 0; i < frames; ++i) {
        double sum = 0;
        for (unsigned c = 0; c < channels; ++c) {
          const std::uint8_t* p = bytes.data() + body + (i * channels + c) * width;
          double v = 0;
          if (format == 3 && bits == 32) {
            float f;
            std::memcpy(&f, p, 4);
            v = f;
          } else if (format == 1 && bits == 16) {
            v = static_cast<std::int16_t>(p[0] | p[1] << 8) / 32768.0;
          } else if (format == 1 && bits == 24) {
            const std::int32_t s = (p[0] << 8 | p[1] << 16 | p[2] << 24);
            v = (s >> 8) / 8388608.0;
          } else if (format == 1 && bits == 32) {
            std::int32_t s;
            std::memcpy(&s, p, 4);
            v = s / 2147483648.0;
          } else {
            return AudioSignal{};
          }
          sum += v;
        }
        audio.samples[i] = static_cast<float>(sum / channels);
      }
      audio.sample_rate = rate;
      return audio;
    }
    at = body + size + (size & 1);
  }
  return AudioSignal{};
}

}  // namespace keypose::testing
