// Markers whose names say nothing about the body (PhoeniX `Channel101…`, Vicon `*12`, `Marker3`, `M07`): one
// word and a number for every label. They cannot be mapped by name; a person can assign them by hand.
#pragma once

#include <string>
#include <vector>

namespace keypose {

// A message naming the unlabelled markers and the way out (the app's mapping dialog, or --mapping FILE),
// or "" when the labels are not all one word plus a number (or fewer than four).
std::string unlabelled_markers_message(const std::vector<std::string>& labels);

}  // namespace keypose
