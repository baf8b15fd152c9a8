// The length unit of a BVH file, which has none: guessed from the skeleton's height.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/io/bvh_sections.h"
#include "core/io/units.h"

namespace keypose::bvh {

namespace {

// The units a BVH file's length is guessed among (metres per unit from core/io/units).
constexpr const char* kGuessedUnits[] = {"m", "cm", "mm", "in", "in/0.45"};

}  // namespace

double median_height(const Take& take, int up) {
  const Eigen::Index frames = take.positions.rows(), joints = take.positions.cols() / 3;
  std::vector<double> extents(static_cast<std::size_t>(frames));
  for (Eigen::Index f = 0; f < frames; ++f) {
    double lo = INFINITY, hi = -INFINITY;
    for (Eigen::Index j = 0; j < joints; ++j) {
      const double v = take.positions(f, 3 * j + up);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    extents[static_cast<std::size_t>(f)] = hi - lo;
  }
  std::nth_element(extents.begin(), extents.begin() + extents.size() / 2, extents.end());
  return extents[extents.size() / 2];
}

LengthUnitChoice guess_length_unit(double height, std::vector<std::string>& warnings) {
  LengthUnitChoice choice;
  if (!(height > 0)) {
    warnings.push_back("BVH: the skeleton has no height; length unit assumed to be cm");
    return {0.01, "cm"};
  }
  double best = INFINITY;
  for (const char* name : kGuessedUnits) {
    const double metres = find_length_unit(name)->metres;
    const double miss = std::abs(std::log(height * metres / 1.45));
    if (miss < best) {
      best = miss;
      choice = {metres, name};
    }
  }
  char buffer[160];
  std::snprintf(
      buffer, sizeof buffer,
      "BVH: length unit guessed as %s from the skeleton's median height of %.4g file units (%.2f m)",
      choice.name.c_str(), height, height * choice.metres);
  warnings.push_back(buffer);
  return choice;
}

}  // namespace keypose::bvh
