#include <cmath>
#include <limits>

#include "core/io/c3d_sections.h"

namespace keypose::c3d {

namespace {

// TRIAL:ACTUAL_START_FIELD and ACTUAL_END_FIELD: 32-bit frame numbers as two 16-bit words (low first).
std::optional<std::size_t> trial_frames(const Parameters& params) {
  auto s0 = params.word("TRIAL:ACTUAL_START_FIELD", 0), s1 = params.word("TRIAL:ACTUAL_START_FIELD", 1);
  auto e0 = params.word("TRIAL:ACTUAL_END_FIELD", 0), e1 = params.word("TRIAL:ACTUAL_END_FIELD", 1);
  if (!s0 || !e0) return std::nullopt;
  const std::uint64_t start = *s0 + (s1 ? static_cast<std::uint64_t>(*s1) << 16 : 0);
  const std::uint64_t end = *e0 + (e1 ? static_cast<std::uint64_t>(*e1) << 16 : 0);
  if (end < start) return std::nullopt;
  return static_cast<std::size_t>(
      std::min<std::uint64_t>(end - start + 1, std::numeric_limits<std::uint32_t>::max()));
}

}  // namespace

Result<FrameCount> frame_count(const Header& header, const Parameters& params,
                               std::vector<std::string>& warnings) {
  FrameCount count;
  count.frames = header.last_frame >= header.first_frame
                     ? static_cast<std::size_t>(header.last_frame - header.first_frame + 1)
                     : 0;
  count.source = "the header's first/last frame";
  if (auto f = params.word("POINT:FRAMES")) {
    const bool overflow = *f == 0xffff || static_cast<std::int16_t>(*f) < 0;
    if (!overflow) {
      count = {*f, "POINT:FRAMES"};
    } else if (auto t = trial_frames(params)) {
      count = {*t, "TRIAL:ACTUAL_START_FIELD/ACTUAL_END_FIELD"};
    } else if (auto lf = params.number("POINT:LONG_FRAMES");
               lf && std::isfinite(*lf) && *lf >= 1 && *lf < 4.3e9) {
      count = {static_cast<std::size_t>(*lf), "POINT:LONG_FRAMES"};
    } else if (*f != 0xffff) {
      count = {*f, "POINT:FRAMES"};  // 32768..65534 read as unsigned
    } else {
      warnings.push_back("C3D: POINT:FRAMES is 65535 (16-bit overflow); used the header's frame range");
    }
  } else {
    warnings.push_back("C3D: POINT:FRAMES is missing; used the header's first/last frame");
  }
  if (count.frames == 0) return fail(ErrorCode::kEmptyInput, count.source + " says the file holds 0 frames");
  return count;
}

}  // namespace keypose::c3d
