#include "core/body/group_rigid_clusters.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace keypose {

std::vector<std::vector<int>> group_rigid_clusters(const Take& take, const RigidClusterOptions& options) {
  const int n = take.marker_count();
  const Eigen::Index frames = take.positions.rows();
  const bool have_valid = take.valid.rows() == frames;
  const Eigen::Index step = std::max<Eigen::Index>(1, frames / std::max(1, options.max_frames));
  // Per pair of markers: the mean and spread of their distance over the sampled frames where both are seen.
  Eigen::MatrixXd spread = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::infinity());
  Eigen::MatrixXd mean = spread;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      double sum = 0, sum2 = 0;
      int count = 0;
      for (Eigen::Index t = 0; t < frames; t += step) {
        if (have_valid && (!take.valid(t, a) || !take.valid(t, b))) continue;
        const auto pa = take.positions.block<1, 3>(t, 3 * a).cast<double>();
        const auto pb = take.positions.block<1, 3>(t, 3 * b).cast<double>();
        if (!pa.allFinite() || !pb.allFinite()) continue;
        const double d = (pa - pb).norm();
        sum += d, sum2 += d * d, ++count;
      }
      if (count < 10) continue;  // too seldom seen together to tell
      const double m = sum / count;
      spread(a, b) = spread(b, a) = std::sqrt(std::max(0.0, sum2 / count - m * m));
      mean(a, b) = mean(b, a) = m;
    }
  std::vector<std::vector<int>> groups(n);
  for (int m = 0; m < n; ++m) groups[m] = {m};
  // Complete linkage: a join's cost is the worst pair's spread; the cheapest allowed join first.
  for (;;) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < groups.size(); ++i)
      for (std::size_t j = i + 1; j < groups.size(); ++j) {
        double worst = 0, widest = 0;
        for (int a : groups[i])
          for (int b : groups[j])
            worst = std::max(worst, spread(a, b)), widest = std::max(widest, mean(a, b));
        if (worst <= options.max_sd_m && widest <= options.max_span_m && worst < best)
          best = worst, bi = i, bj = j;
      }
    if (!std::isfinite(best)) break;
    groups[bi].insert(groups[bi].end(), groups[bj].begin(), groups[bj].end());
    groups.erase(groups.begin() + static_cast<std::ptrdiff_t>(bj));
  }
  for (auto& g : groups) std::sort(g.begin(), g.end());
  std::sort(groups.begin(), groups.end());
  return groups;
}

}  // namespace keypose
