#include "core/keypose/segment_error_table.h"

#include <algorithm>

namespace keypose {

SegmentErrorTable::SegmentErrorTable(const MatrixRX& positions) : centred_(positions) {
  accumulate();
}

SegmentErrorTable::SegmentErrorTable(const MatrixRXf& positions) : centred_(positions.cast<double>()) {
  accumulate();
}

void SegmentErrorTable::accumulate() {
  const Eigen::RowVectorXd mean = centred_.colwise().mean();
  centred_.rowwise() -= mean;
  sum_ = MatrixRX::Zero(centred_.rows() + 1, centred_.cols());
  index_sum_ = MatrixRX::Zero(centred_.rows() + 1, centred_.cols());
  square_.assign(static_cast<size_t>(centred_.rows() + 1), 0.0);
  for (Eigen::Index t = 0; t < centred_.rows(); ++t) {
    sum_.row(t + 1) = sum_.row(t) + centred_.row(t);
    index_sum_.row(t + 1) = index_sum_.row(t) + static_cast<double>(t) * centred_.row(t);
    square_[static_cast<size_t>(t + 1)] = square_[static_cast<size_t>(t)] + centred_.row(t).squaredNorm();
  }
}

double SegmentErrorTable::squared_error(int a, int b) const {
  if (b <= a) return 0;
  const double length = b - a;
  // With m = t − a = 0..L and u = m / L: Σu = (L + 1)/2, Σu² = Σ(1 − u)² = (L + 1)(2L + 1)/(6L).
  const double sum_u = (length + 1) / 2;
  const double sum_u2 = (length + 1) * (2 * length + 1) / (6 * length);
  const double sum_u_1mu = sum_u - sum_u2;
  // One pass over the columns (no temporaries: the dynamic programme calls this ~10⁶ times).
  const Eigen::Index columns = centred_.cols();
  const double* pa = centred_.data() + a * columns;
  const double* pb = centred_.data() + b * columns;
  const double *s_lo = sum_.data() + a * columns, *s_hi = sum_.data() + (b + 1) * columns;
  const double *i_lo = index_sum_.data() + a * columns, *i_hi = index_sum_.data() + (b + 1) * columns;
  double cross = 0, aa = 0, bb = 0, ab = 0;  // cross = Σ_t p_t · rebuilt_t
  for (Eigen::Index c = 0; c < columns; ++c) {
    const double all = s_hi[c] - s_lo[c];                            // Σ p_t
    const double toward_b = (i_hi[c] - i_lo[c] - a * all) / length;  // Σ u p_t
    cross += pa[c] * (all - toward_b) + pb[c] * toward_b;
    aa += pa[c] * pa[c];
    bb += pb[c] * pb[c];
    ab += pa[c] * pb[c];
  }
  const double squares = square_[static_cast<size_t>(b + 1)] - square_[static_cast<size_t>(a)];
  const double rebuilt = (aa + bb) * sum_u2 + 2 * ab * sum_u_1mu;  // Σ_t ‖rebuilt_t‖²
  return std::max(0.0, squares - 2 * cross + rebuilt);
}

}  // namespace keypose
