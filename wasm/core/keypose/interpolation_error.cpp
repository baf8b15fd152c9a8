#include "core/keypose/interpolation_error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace keypose {

namespace {

// Mean per-marker distance (metres) between the motion and its piecewise-linear rebuild through anchors.
// p: floats (a body motion's) or doubles; the arithmetic in double.
template <typename Positions>
double rebuild_error(const Positions& p, const std::vector<int>& anchors) {
  const Eigen::Index markers = p.cols() / 3;
  double total = 0;
  for (size_t k = 0; k + 1 < anchors.size(); ++k) {
    const int a = anchors[k], b = anchors[k + 1];
    // Frame b is scored by the next span (or below, for the last anchor).
    for (int t = a; t < b; ++t) {
      const double u = static_cast<double>(t - a) / (b - a);
      for (Eigen::Index m = 0; m < markers; ++m) {
        const Eigen::Vector3d rebuilt = ((1 - u) * p.template block<1, 3>(a, 3 * m).template cast<double>() +
                                         u * p.template block<1, 3>(b, 3 * m).template cast<double>())
                                            .transpose();
        total += (p.template block<1, 3>(t, 3 * m).transpose().template cast<double>() - rebuilt).norm();
      }
    }
  }
  return total / static_cast<double>(p.rows() * markers);
}

template <typename Positions>
Result<InterpolationError> error_of(const Positions& positions, const std::vector<int>& keypose_frames) {
  const int n = static_cast<int>(positions.rows());
  if (n < 2) return make_error(ErrorCode::kEmptyInput, "interpolation_error: fewer than 2 frames");
  if (positions.cols() == 0 || positions.cols() % 3 != 0)
    return make_error(ErrorCode::kInvalidArgument, "interpolation_error: positions have " +
                                                       std::to_string(positions.cols()) +
                                                       " columns, expected 3·#markers");
  std::vector<int> inner;
  for (int f : keypose_frames)
    if (f > 0 && f < n - 1) inner.push_back(f);
  std::sort(inner.begin(), inner.end());
  inner.erase(std::unique(inner.begin(), inner.end()), inner.end());
  if (inner.empty())
    return make_error(ErrorCode::kNotEnoughData, "interpolation_error: no keypose inside the take");

  std::vector<int> anchors{0};
  anchors.insert(anchors.end(), inner.begin(), inner.end());
  anchors.push_back(n - 1);
  const int k = static_cast<int>(inner.size());
  std::vector<int> uniform{0};
  for (int i = 1; i <= k; ++i) {
    const int f = static_cast<int>(std::lround(static_cast<double>(i) * (n - 1) / (k + 1)));
    if (f > uniform.back() && f < n - 1) uniform.push_back(f);
  }
  uniform.push_back(n - 1);

  InterpolationError out;
  out.pose_count = k;
  out.keypose_mm = 1000 * rebuild_error(positions, anchors);
  out.uniform_mm = 1000 * rebuild_error(positions, uniform);
  return out;
}

}  // namespace

Result<InterpolationError> interpolation_error(const MatrixRX& positions,
                                               const std::vector<int>& keypose_frames) {
  return error_of(positions, keypose_frames);
}

Result<InterpolationError> interpolation_error(const MatrixRXf& positions,
                                               const std::vector<int>& keypose_frames) {
  return error_of(positions, keypose_frames);
}

}  // namespace keypose
