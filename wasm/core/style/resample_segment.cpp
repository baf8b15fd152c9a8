#include "core/style/resample_segment.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace keypose {

MatrixRX resample_segment(const MatrixRX& rows, int frames) {
  assert(rows.rows() >= 2 && frames >= 2);
  const double last = static_cast<double>(rows.rows() - 1);
  MatrixRX out(frames, rows.cols());
  for (int l = 0; l < frames; ++l) {
    const double t = last * l / (frames - 1);
    const Eigen::Index a = std::min(static_cast<Eigen::Index>(std::floor(t)), rows.rows() - 2);
    const double u = t - a;
    out.row(l) = (1 - u) * rows.row(a) + u * rows.row(a + 1);
  }
  return out;
}

}  // namespace keypose
