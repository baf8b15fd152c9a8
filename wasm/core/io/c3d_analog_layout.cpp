#include <cmath>

#include "core/io/c3d_sections.h"

namespace keypose::c3d {

std::size_t analog_per_frame(const Header& header, const Parameters& params, const PointLayout& layout,
                             std::size_t frames, std::vector<std::string>& warnings) {
  const std::size_t from_header = header.analog_per_frame;
  const auto channels = params.word("ANALOG:USED");
  if (!channels) return from_header;
  std::size_t samples = header.analog_samples;
  if (auto ar = params.number("ANALOG:RATE"); ar && std::isfinite(*ar) && *ar > 0) {
    const double ratio = *ar / layout.rate;
    if (ratio >= 0.5 && ratio < 65536) samples = static_cast<std::size_t>(std::lround(ratio));
  }
  const std::size_t from_params = static_cast<std::size_t>(*channels) * samples;
  if (from_params == from_header) return from_header;
  auto fills = [&](std::size_t analog) {
    const std::uint64_t need = layout.frame_bytes(analog) * frames;
    return need <= layout.data_bytes && layout.data_bytes - need < kBlock;
  };
  const bool use_params = fills(from_params) && !fills(from_header);
  warnings.push_back("C3D: ANALOG:USED × samples per frame is " + std::to_string(from_params) +
                     " but the header says " + std::to_string(from_header) +
                     " analog values per frame; used " + (use_params ? "the parameters" : "the header"));
  return use_params ? from_params : from_header;
}

}  // namespace keypose::c3d
