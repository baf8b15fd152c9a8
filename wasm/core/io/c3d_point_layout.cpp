#include <cmath>

#include "core/io/c3d_sections.h"

namespace keypose::c3d {

namespace {

// Data start: POINT:DATA_START, else the header's word 9 (PhoeniX files write DATA_START = 0); a block
// inside the header or the parameters, or beyond the file, is not a data start.
Result<std::size_t> data_start_block(ByteView bytes, const Header& header, const Parameters& params,
                                     std::vector<std::string>& warnings) {
  const std::size_t first_valid_block = header.param_block + 1;
  auto plausible = [&](std::size_t b) { return b >= first_valid_block && (b - 1) * kBlock <= bytes.size; };
  const std::uint16_t h = header.data_start;
  if (auto ds = params.word("POINT:DATA_START")) {
    if (plausible(*ds)) {
      if (*ds != h)
        warnings.push_back("C3D: POINT:DATA_START is block " + std::to_string(*ds) + " but the header says " +
                           std::to_string(h) + "; used POINT:DATA_START");
      return static_cast<std::size_t>(*ds);
    }
    if (plausible(h)) {
      warnings.push_back("C3D: POINT:DATA_START is " + std::to_string(*ds) +
                         ", not a valid block; used the header's data start (block " + std::to_string(h) +
                         ")");
      return static_cast<std::size_t>(h);
    }
    return fail(ErrorCode::kMalformedFile, "POINT:DATA_START is " + std::to_string(*ds) +
                                               " and the header's data-start word is " + std::to_string(h) +
                                               ": no valid data section");
  }
  if (plausible(h)) return static_cast<std::size_t>(h);
  return fail(ErrorCode::kMalformedFile, "POINT:DATA_START is missing and the header's data-start word is " +
                                             std::to_string(h) + ": no valid data section");
}

}  // namespace

Result<PointLayout> point_layout(ByteView bytes, const Header& header, const Parameters& params,
                                 std::vector<std::string>& warnings) {
  PointLayout layout;
  // Points per frame.
  layout.used = header.points;
  if (auto u = params.word("POINT:USED")) {
    if (*u != header.points)
      warnings.push_back("C3D: POINT:USED is " + std::to_string(*u) + " but the header says " +
                         std::to_string(header.points) + " points; used POINT:USED");
    layout.used = *u;
  } else {
    warnings.push_back("C3D: POINT:USED is missing; used the header's point count " +
                       std::to_string(header.points));
  }
  if (layout.used == 0) return fail(ErrorCode::kEmptyInput, "POINT:USED is 0: the file holds no 3D points");

  // Scale: its sign says integer (positive) or float (negative) data.
  layout.scale = header.scale;
  if (auto s = params.number("POINT:SCALE")) layout.scale = *s;
  if (!std::isfinite(layout.scale) || layout.scale == 0) {
    if (std::isfinite(header.scale) && header.scale != 0) {
      warnings.push_back("C3D: POINT:SCALE is 0 or not a number; used the header's scale");
      layout.scale = header.scale;
    } else {
      return fail(ErrorCode::kMalformedFile, "POINT:SCALE is 0 or not a number and so is the header's scale");
    }
  }
  layout.is_float = layout.scale < 0;
  layout.word_bytes = layout.is_float ? 4 : 2;

  // Frame rate.
  layout.rate = header.rate;
  if (auto r = params.number("POINT:RATE")) {
    if (std::isfinite(*r) && *r > 0)
      layout.rate = *r;
    else
      warnings.push_back("C3D: POINT:RATE is not positive; used the header's rate");
  }
  if (!std::isfinite(layout.rate) || layout.rate <= 0)
    return fail(ErrorCode::kMalformedFile, "POINT:RATE and the header's frame rate are both 0 or invalid");

  auto block = data_start_block(bytes, header, params, warnings);
  if (!block) return block.error();
  layout.data_start = (*block - 1) * kBlock;
  layout.data_bytes = bytes.size - layout.data_start;
  return layout;
}

}  // namespace keypose::c3d
