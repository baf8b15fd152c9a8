#include "core/rhythm/read_beat_annotations.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace keypose {

Result<std::vector<double>> read_beat_annotations(std::string_view text) {
  std::vector<double> times;
  size_t pos = 0;
  int line_number = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const size_t start = line.find_first_not_of(" \t\r,");
    if (start == std::string_view::npos) continue;
    const size_t stop = line.find_first_of(" \t\r,", start);
    const std::string field(
        line.substr(start, stop == std::string_view::npos ? std::string_view::npos : stop - start));
    char* parsed_end = nullptr;
    const double t = std::strtod(field.c_str(), &parsed_end);
    if (parsed_end != field.c_str() + field.size() || !std::isfinite(t) || t < 0)
      return make_error(ErrorCode::kMalformedFile, "beat annotations line " + std::to_string(line_number) +
                                                       ": '" + field + "' is not a time in seconds");
    if (!times.empty() && t < times.back())
      return make_error(ErrorCode::kMalformedFile, "beat annotations line " + std::to_string(line_number) +
                                                       ": " + field +
                                                       " s is earlier than the beat before it");
    times.push_back(t);
  }
  return times;
}

}  // namespace keypose
