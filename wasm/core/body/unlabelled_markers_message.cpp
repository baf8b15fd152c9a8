#include "core/body/unlabelled_markers_message.h"

#include <cctype>

#include "core/body/marker_set_aliases.h"

namespace keypose {

std::string unlabelled_markers_message(const std::vector<std::string>& labels) {
  if (labels.size() < 4) return "";
  std::string stem;
  for (const auto& label : labels) {
    const std::string name = marker_base_name(label);
    std::size_t end = name.size();
    while (end > 0 && std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
    if (end == name.size()) return "";  // a label without a number names something
    const std::string word = name.substr(0, end);
    if (&label == &labels.front())
      stem = word;
    else if (word != stem)
      return "";
  }
  return "the " + std::to_string(labels.size()) + " markers are unlabelled (" + labels.front() + " … " +
         labels.back() +
         "): their names do not say where on the body each one is; assign them to body markers by hand in "
         "the "
         "app's mapping dialog (or give a mapping file with --mapping)";
}

}  // namespace keypose
