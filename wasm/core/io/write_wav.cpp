#include "core/io/write_wav.h"

#include <algorithm>
#include <cmath>

namespace keypose {
namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void put_u16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}
void put_tag(std::vector<std::uint8_t>& out, const char* tag) {
  out.insert(out.end(), tag, tag + 4);
}

}  // namespace

std::vector<std::uint8_t> write_wav(const AudioSignal& audio) {
  const std::size_t max_samples = (0x7FFFFFFFu - 44) / 2;
  const std::uint32_t count = static_cast<std::uint32_t>(std::min(audio.samples.size(), max_samples));
  const double rate_d = std::isfinite(audio.sample_rate) ? std::clamp(audio.sample_rate, 0.0, 1.0e9) : 0.0;
  const std::uint32_t rate = static_cast<std::uint32_t>(std::lround(rate_d));
  const std::uint32_t data_bytes = count * 2;

  std::vector<std::uint8_t> out;
  out.reserve(44 + data_bytes);
  put_tag(out, "RIFF");
  put_u32(out, 36 + data_bytes);
  put_tag(out, "WAVE");
  put_tag(out, "fmt ");
  put_u32(out, 16);        // fmt chunk size
  put_u16(out, 1);         // PCM
  put_u16(out, 1);         // channels
  put_u32(out, rate);      // sample rate
  put_u32(out, rate * 2);  // byte rate
  put_u16(out, 2);         // block align
  put_u16(out, 16);        // bits per sample
  put_tag(out, "data");
  put_u32(out, data_bytes);
  for (std::uint32_t i = 0; i < count; ++i) {
    const float s = audio.samples[i];
    const double v = std::isnan(s) ? 0.0 : std::clamp(static_cast<double>(s), -1.0, 1.0);
    const auto q = static_cast<std::int16_t>(std::lround(v * 32767.0));
    put_u16(out, static_cast<std::uint16_t>(q));
  }
  return out;
}

}  // namespace keypose
