#include "core/signal/fill_gaps.h"

#include <cassert>
#include <utility>

namespace keypose {

FilledPositions fill_gaps(MatrixRXf positions, const ValidityRX& valid) {
  assert(valid.rows() == positions.rows() && 3 * valid.cols() == positions.cols());
  const Eigen::Index frames = positions.rows();
  FilledPositions out{std::move(positions), 0.0, {}};
  // Only gap samples are written, and only valid samples are read: filling in place is safe.
  const MatrixRXf& source = out.positions;
  Eigen::Index filled = 0;
  for (Eigen::Index m = 0; m < valid.cols(); ++m) {
    Eigen::Index previous = -1;  // last valid frame seen
    for (Eigen::Index t = 0; t <= frames; ++t) {
      if (t < frames && !valid(t, m)) continue;
      // Frames previous+1 .. t-1 are a gap (t == frames or valid).
      const Eigen::Index gap_start = previous + 1;
      if (t > gap_start) {
        if (previous < 0 && t == frames) {
          out.never_valid.push_back(static_cast<int>(m));
          break;
        }
        for (Eigen::Index g = gap_start; g < t; ++g) {
          Eigen::RowVector3d value;
          if (previous < 0) {
            value = source.block<1, 3>(t, 3 * m).cast<double>();
          } else if (t == frames) {
            value = source.block<1, 3>(previous, 3 * m).cast<double>();
          } else {
            const double a = double(g - previous) / double(t - previous);
            value = (1 - a) * source.block<1, 3>(previous, 3 * m).cast<double>() +
                    a * source.block<1, 3>(t, 3 * m).cast<double>();
          }
          out.positions.block<1, 3>(g, 3 * m) = value.cast<float>();
          ++filled;
        }
      }
      previous = t;
    }
  }
  const double total = double(frames) * double(valid.cols());
  out.filled_share = total > 0 ? filled / total : 0.0;
  return out;
}

}  // namespace keypose
