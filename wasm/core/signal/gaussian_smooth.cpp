#include "core/signal/gaussian_smooth.h"

#include <cmath>
#include <vector>

namespace keypose {

MatrixRX gaussian_smooth(const MatrixRX& signal, double sigma_frames) {
  if (!(sigma_frames > 0) || signal.rows() < 2) return signal;
  const int radius = static_cast<int>(std::ceil(3 * sigma_frames));
  std::vector<double> kernel(2 * radius + 1);
  for (int k = -radius; k <= radius; ++k)
    kernel[k + radius] = std::exp(-0.5 * (k * k) / (sigma_frames * sigma_frames));
  const Eigen::Index n = signal.rows();
  MatrixRX out(n, signal.cols());
  for (Eigen::Index t = 0; t < n; ++t) {
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(signal.cols());
    double weight = 0;
    for (int k = -radius; k <= radius; ++k) {
      const Eigen::Index s = t + k;
      if (s < 0 || s >= n) continue;
      sum += kernel[k + radius] * signal.row(s);
      weight += kernel[k + radius];
    }
    out.row(t) = sum / weight;
  }
  return out;
}

}  // namespace keypose
