#include "core/io/c3d_sections.h"

namespace keypose::c3d {

Result<Header> read_header(ByteView bytes, std::vector<std::string>& warnings) {
  if (bytes.data == nullptr || bytes.size == 0) return fail(ErrorCode::kEmptyInput, "the input is empty");
  if (bytes.size < 2 || bytes.data[1] != 0x50)
    return fail(ErrorCode::kUnsupportedFormat, "not a C3D file (header byte 2 is not the key 0x50)");
  if (bytes.size < kBlock)
    return fail(ErrorCode::kMalformedFile, "header: the file holds " + std::to_string(bytes.size) +
                                               " bytes, less than the 512-byte header block");
  Header h;
  h.dec = Decoder{bytes.data, bytes.size, Processor::kIntel};
  h.param_block = bytes.data[0];
  if (h.param_block < 2)
    return fail(ErrorCode::kMalformedFile, "header: the parameter section pointer (byte 1) is " +
                                               std::to_string(h.param_block) + ", it must be 2 or more");
  h.param_start = (h.param_block - 1) * kBlock;
  if (!h.dec.fits(h.param_start, 4))
    return fail(ErrorCode::kMalformedFile, "parameter section: block " + std::to_string(h.param_block) +
                                               " is beyond the end of the file (" +
                                               std::to_string(bytes.size) + " bytes)");
  const int processor = bytes.data[h.param_start + 3];
  if (processor == 84 || processor == 85 || processor == 86) {
    h.dec.proc = static_cast<Processor>(processor);
  } else {
    // Some writers leave this byte 0; the header's point count tells the byte order.
    const std::uint16_t le = static_cast<std::uint16_t>(bytes.data[3] << 8 | bytes.data[2]);
    const std::uint16_t be = static_cast<std::uint16_t>(bytes.data[2] << 8 | bytes.data[3]);
    h.dec.proc = (be < le) ? Processor::kMips : Processor::kIntel;
    warnings.push_back("C3D: parameter section: unknown processor type " + std::to_string(processor) +
                       ", assumed " + (h.dec.proc == Processor::kMips ? "SGI/MIPS (big-endian)" : "Intel"));
  }
  h.points = h.dec.u16(2);
  h.analog_per_frame = h.dec.u16(4);
  h.first_frame = h.dec.u16(6);
  h.last_frame = h.dec.u16(8);
  h.scale = h.dec.f32(12);
  h.data_start = h.dec.u16(16);
  h.analog_samples = h.dec.u16(18);
  h.rate = h.dec.f32(20);
  return h;
}

}  // namespace keypose::c3d
