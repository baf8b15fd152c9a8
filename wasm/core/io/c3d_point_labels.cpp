#include <algorithm>

#include "core/io/c3d_sections.h"

namespace keypose::c3d {

std::vector<std::string> point_labels(const Parameters& params, std::size_t used,
                                      std::vector<std::string>& warnings) {
  std::vector<std::string> labels;
  if (auto l = params.strings("POINT:LABELS")) {
    labels = *l;
    for (int k = 2; k < 1000; ++k) {
      auto more = params.strings("POINT:LABELS" + std::to_string(k));
      if (!more) break;
      labels.insert(labels.end(), more->begin(), more->end());
    }
    if (labels.size() != used)
      warnings.push_back(
          "C3D: POINT:LABELS has " + std::to_string(labels.size()) + " entries but POINT:USED is " +
          std::to_string(used) +
          (labels.size() < used ? "; unnamed points got names M###" : "; extra labels ignored"));
  } else {
    warnings.push_back("C3D: POINT:LABELS is missing; points named M001, M002, ...");
  }
  labels.resize(std::min(labels.size(), used));
  for (std::size_t i = labels.size(); i < used; ++i) {
    std::string name = std::to_string(i + 1);
    labels.push_back("M" + std::string(name.size() < 3 ? 3 - name.size() : 0, '0') + name);
  }
  return labels;
}

}  // namespace keypose::c3d
