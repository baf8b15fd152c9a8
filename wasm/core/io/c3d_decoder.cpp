#include "core/io/c3d_decoder.h"

#include <cmath>
#include <cstring>

namespace keypose::c3d {

double Decoder::f32(std::size_t o) const {
  if (proc == Processor::kDec) {
    // VAX F_floating: two little-endian 16-bit words, the first holding sign, exponent and the high
    // mantissa; exponent bias 128 with the binary point before the hidden bit, so value = IEEE / 4.
    const std::uint32_t bits = static_cast<std::uint32_t>(d[o + 1]) << 24 |
                               static_cast<std::uint32_t>(d[o]) << 16 |
                               static_cast<std::uint32_t>(d[o + 3]) << 8 | d[o + 2];
    const int exponent = static_cast<int>(bits >> 23 & 0xff);
    if (exponent == 0) return 0.0;  // zero (or a reserved operand, read as zero)
    const double mantissa = 1.0 + static_cast<double>(bits & 0x7fffff) / 8388608.0;
    const double value = std::ldexp(mantissa, exponent - 129);
    return (bits >> 31) ? -value : value;
  }
  std::uint32_t bits =
      proc == Processor::kMips
          ? (static_cast<std::uint32_t>(d[o]) << 24 | static_cast<std::uint32_t>(d[o + 1]) << 16 |
             static_cast<std::uint32_t>(d[o + 2]) << 8 | d[o + 3])
          : (static_cast<std::uint32_t>(d[o + 3]) << 24 | static_cast<std::uint32_t>(d[o + 2]) << 16 |
             static_cast<std::uint32_t>(d[o + 1]) << 8 | d[o]);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

}  // namespace keypose::c3d
