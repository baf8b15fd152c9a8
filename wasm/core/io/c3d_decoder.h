// C3D numbers in the file's processor format (c3d.org: parameter section byte 4, 84 Intel, 85 DEC/VAX,
// 86 SGI/MIPS): little-endian words for Intel and DEC, big-endian for MIPS; IEEE floats, except DEC's VAX
// F_floating. The caller bounds-checks every offset (fits).
#pragma once

#include <cstddef>
#include <cstdint>

namespace keypose::c3d {

enum class Processor { kIntel = 84, kDec = 85, kMips = 86 };

struct Decoder {
  const std::uint8_t* d = nullptr;
  std::size_t n = 0;
  Processor proc = Processor::kIntel;

  bool fits(std::size_t offset, std::size_t length) const { return offset <= n && length <= n - offset; }
  std::uint16_t u16(std::size_t o) const {
    return proc == Processor::kMips ? static_cast<std::uint16_t>(d[o] << 8 | d[o + 1])
                                    : static_cast<std::uint16_t>(d[o + 1] << 8 | d[o]);
  }
  std::int16_t i16(std::size_t o) const { return static_cast<std::int16_t>(u16(o)); }
  double f32(std::size_t o) const;  // the 4-byte float at o
};

}  // namespace keypose::c3d
