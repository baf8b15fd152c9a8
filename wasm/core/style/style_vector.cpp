#include "core/style/style_vector.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace keypose {

Result<Eigen::VectorXd> style_vector(const MatrixRX& p, int start, int end,
                                     const StyleVectorOptions& options) {
  if (options.frames < 2)
    return make_error(ErrorCode::kInvalidArgument,
                      "style_vector: frames " + std::to_string(options.frames) + " must be at least 2");
  if (start < 0 || end >= p.rows() || end <= start)
    return make_error(ErrorCode::kInvalidArgument,
                      "style_vector: segment frames " + std::to_string(start) + ".." + std::to_string(end) +
                          " are not a range of at least two frames inside the take's " +
                          std::to_string(p.rows()) + " frames");
  const MatrixRX segment = p.middleRows(start, end - start + 1);
  auto normalised = normalize_motion(segment, options.normalize);
  if (!normalised) return normalised.error();
  const MatrixRX& nr = *normalised;
  const Eigen::Index width = nr.cols();
  const double last = static_cast<double>(nr.rows() - 1);
  Eigen::VectorXd out(options.frames * width);
  for (int l = 0; l < options.frames; ++l) {
    const double t = last * l / (options.frames - 1);
    const Eigen::Index a = std::min(static_cast<Eigen::Index>(std::floor(t)), nr.rows() - 2);
    const double u = t - a;
    out.segment(l * width, width) = ((1 - u) * nr.row(a) + u * nr.row(a + 1)).transpose();
  }
  return out;
}

}  // namespace keypose
