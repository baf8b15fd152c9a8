// The median of a list of values (the upper one of the middle two for an even count), for the robust
// summaries the body readers take over frames.
#pragma once

#include <vector>

namespace keypose {

double median(std::vector<double> values, double if_empty = 0);

}  // namespace keypose
