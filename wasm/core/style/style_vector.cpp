#include "core/style/style_vector.h"

#include <string>

#include "core/style/resample_segment.h"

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
  const MatrixRX resampled = resample_segment(*normalised, options.frames);
  const Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(resampled.data(), resampled.size());
  return out;
}

}  // namespace keypose
