#include "core/style/rebuild_style_segment.h"

#include <string>

#include "core/body/body_model.h"
#include "core/lowdim/normalize_motion.h"
#include "core/style/resample_segment.h"

namespace keypose {

Result<MatrixRX> rebuild_style_segment(const Eigen::VectorXd& vector, int frames) {
  const Eigen::Index width = 3 * kBodyMarkerCount;
  if (vector.size() % width != 0 || vector.size() / width < 2 || frames < 2)
    return make_error(ErrorCode::kInvalidArgument,
                      "rebuild_style_segment: " + std::to_string(vector.size()) + " values to " +
                          std::to_string(frames) +
                          " frames: needs frames·99 values with at least two frames, and 2 frames or more");
  if (!vector.allFinite())
    return make_error(ErrorCode::kInvalidArgument, "rebuild_style_segment: non-finite values");
  const MatrixRX model_frames = Eigen::Map<const MatrixRX>(vector.data(), vector.size() / width, width);
  return normalize_motion(resample_segment(model_frames, frames), {NormalizeFrame::kEachFrame});
}

}  // namespace keypose
