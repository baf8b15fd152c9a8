#include "core/signal/gaussian_smooth.h"

#include <cmath>
#include <utility>
#include <vector>

namespace keypose {

namespace {

template <typename Matrix>
Matrix smooth_in_place(Matrix signal, double sigma_frames) {
  if (!(sigma_frames > 0) || signal.rows() < 2) return signal;
  const int radius = static_cast<int>(std::ceil(3 * sigma_frames));
  std::vector<double> kernel(2 * radius + 1);
  for (int k = -radius; k <= radius; ++k)
    kernel[k + radius] = std::exp(-0.5 * (k * k) / (sigma_frames * sigma_frames));
  const Eigen::Index n = signal.rows();
  // Row t is overwritten at step t, but steps t+1 .. t+radius still need it: the last radius+1 rows as they
  // were are kept in a ring (row s in slot s mod radius+1). The sums are those of the out-of-place version.
  Matrix ring(radius + 1, signal.cols());
  Eigen::RowVectorXd sum(signal.cols());
  for (Eigen::Index t = 0; t < n; ++t) {
    ring.row(t % (radius + 1)) = signal.row(t);
    sum.setZero();
    double weight = 0;
    for (int k = -radius; k <= radius; ++k) {
      const Eigen::Index s = t + k;
      if (s < 0 || s >= n) continue;
      sum +=
          kernel[k + radius] * (s <= t ? ring.row(s % (radius + 1)) : signal.row(s)).template cast<double>();
      weight += kernel[k + radius];
    }
    signal.row(t) = (sum / weight).template cast<typename Matrix::Scalar>();
  }
  return signal;
}

}  // namespace

MatrixRX gaussian_smooth(MatrixRX signal, double sigma_frames) {
  return smooth_in_place(std::move(signal), sigma_frames);
}

MatrixRXf gaussian_smooth(MatrixRXf signal, double sigma_frames) {
  return smooth_in_place(std::move(signal), sigma_frames);
}

}  // namespace keypose
