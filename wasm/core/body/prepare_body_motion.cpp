#include "core/body/prepare_body_motion.h"

#include <cmath>

#include "core/body/map_joints_to_body.h"
#include "core/body/map_markers_to_body.h"
#include "core/signal/fill_gaps.h"
#include "core/signal/gaussian_smooth.h"

namespace keypose {

Result<BodyMotion> prepare_body_motion(const Take& take, const PrepareOptions& options) {
  if (take.frame_count() == 0) return make_error(ErrorCode::kEmptyInput, "the take has no frames");
  if (!(take.fps > 0) || !std::isfinite(take.fps))
    return make_error(ErrorCode::kInvalidArgument, "the take has no valid frame rate");
  // Few body marker names: a skeleton (BVH, ASF/AMC, JSON joints), mapped by virtual markers on its joints.
  if (count_body_markers(take.labels) < options.min_body_markers) {
    auto joints = map_joints_to_body(take);
    if (!joints) return joints.error();
    BodyMotion motion = std::move(*joints);
    motion.positions = gaussian_smooth(motion.positions, options.smooth_sigma_s * take.fps);
    for (const auto& w : take.warnings) motion.warnings.push_back(w);
    return motion;
  }
  auto mapped = map_markers_to_body(take);
  if (!mapped) return mapped.error();
  BodyMotion motion = std::move(mapped->motion);
  const FilledPositions filled = fill_gaps(motion.positions, mapped->valid);
  motion.filled_share = filled.filled_share;
  if (!filled.never_valid.empty())
    motion.warnings.push_back(std::to_string(filled.never_valid.size()) + " body markers are never visible");
  motion.positions = gaussian_smooth(filled.positions, options.smooth_sigma_s * take.fps);
  for (const auto& w : take.warnings) motion.warnings.push_back(w);
  return motion;
}

}  // namespace keypose
