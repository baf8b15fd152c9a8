#include <algorithm>

#include "core/io/c3d_sections.h"

namespace keypose::c3d {

std::string subject_of(const std::vector<std::string>& labels, const Parameters& params,
                       std::vector<std::string>& warnings) {
  std::map<std::string, int> prefixes;
  for (const auto& l : labels) {
    const auto colon = l.find(':');
    if (colon != std::string::npos && colon > 0) ++prefixes[l.substr(0, colon)];
  }
  if (!prefixes.empty()) {
    auto best = std::max_element(prefixes.begin(), prefixes.end(),
                                 [](const auto& a, const auto& b) { return a.second < b.second; });
    if (prefixes.size() > 1)
      warnings.push_back("C3D: the labels carry " + std::to_string(prefixes.size()) +
                         " subject prefixes; subject is the most frequent, '" + best->first + "'");
    return best->first;
  }
  if (auto names = params.strings("SUBJECTS:NAMES"); names && names->size() == 1) return (*names)[0];
  return "";
}

}  // namespace keypose::c3d
