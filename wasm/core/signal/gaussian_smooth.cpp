#include "core/signal/gaussian_smooth.h"

#include <cmath>
#include <vector>

namespace keypose {

MatrixRX gaussian_smooth(MatrixRX signal, double sigma_frames) {
  if (!(sigma_frames > 0) || signal.rows() < 2) return signal;
  const int radius = static_cast<int>(std::ceil(3 * sigma_frames));
  std::vector<double> kernel(2 * radius + 1);
  for (int k = -radius; k <= radius; ++k)
    kernel[k + radius] = std::exp(-0.5 * (k * k) / (sigma_frames * sigma_frames));
  const Eigen::Index n = signal.rows();
  // Row t is overwritten at step t, but steps t+1 .. t+radius still need it: the last radius+1 rows as they
  // were are kept in a ring (row s in slot s mod radius+1). The sums are those of the out-of-place version.
  MatrixRX ring(radius + 1, signal.cols());
  Eigen::RowVectorXd sum(signal.cols());
  for (Eigen::Index t = 0; t < n; ++t) {
    ring.row(t % (radius + 1)) = signal.row(t);
    sum.setZero();
    double weight = 0;
    for (int k = -radius; k <= radius; ++k) {
      const Eigen::Index s = t + k;
      if (s < 0 || s >= n) continue;
      sum += kernel[k + radius] * (s <= t ? ring.row(s % (radius + 1)) : signal.row(s));
      weight += kernel[k + radius];
    }
    signal.row(t) = sum / weight;
  }
  return signal;
}

}  // namespace keypose
