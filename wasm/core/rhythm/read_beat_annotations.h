// Beat annotations as text: one beat per line, its time in seconds in the first column (further columns such
// as the beat-in-bar are ignored), '#' starts a comment, blank lines are skipped. Whitespace or commas
// separate.
#pragma once

#include <string_view>
#include <vector>

#include "core/result.h"

namespace keypose {

// Times in seconds, non-decreasing as in the file. kMalformedFile naming the line for a first column that is
// not a finite number >= 0 or a time earlier than the line before.
Result<std::vector<double>> read_beat_annotations(std::string_view text);

}  // namespace keypose
