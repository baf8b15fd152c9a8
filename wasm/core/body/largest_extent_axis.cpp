#include "core/body/largest_extent_axis.h"

#include <algorithm>
#include <limits>

#include "core/signal/median.h"

namespace keypose {

Eigen::Index largest_extent_axis(const Take& take, const std::vector<Eigen::Index>& frames) {
  const bool have_valid = take.valid.rows() == take.positions.rows();
  auto seen = [&](Eigen::Index t, int m) {
    return (!have_valid || take.valid(t, m)) && take.positions.block<1, 3>(t, 3 * m).allFinite();
  };
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    std::vector<double> spans;
    for (Eigen::Index t : frames) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int m = 0; m < take.marker_count(); ++m)
        if (seen(t, m))
          lo = std::min(lo, double(take.positions(t, 3 * m + k))),
          hi = std::max(hi, double(take.positions(t, 3 * m + k)));
      if (hi >= lo) spans.push_back(hi - lo);
    }
    extent(k) = median(spans);
  }
  Eigen::Index axis = 2;
  if (extent(2) < 1.2 * extent.head<2>().maxCoeff()) extent.maxCoeff(&axis);
  return axis;
}

}  // namespace keypose
