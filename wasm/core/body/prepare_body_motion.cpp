#include "core/body/prepare_body_motion.h"

#include <cmath>

#include "core/body/fit_upright_and_scale.h"
#include "core/body/map_joints_to_body.h"
#include "core/body/map_markers_to_body.h"
#include "core/signal/fill_gaps.h"
#include "core/signal/gaussian_smooth.h"

namespace keypose {

namespace {

// release: the same take, whose positions are freed once mapped (nullptr to keep them).
Result<BodyMotion> prepare(const Take& take, const PrepareOptions& options, Take* release) {
  if (take.frame_count() == 0) return make_error(ErrorCode::kEmptyInput, "the take has no frames");
  if (!(take.fps > 0) || !std::isfinite(take.fps))
    return make_error(ErrorCode::kInvalidArgument, "the take has no valid frame rate");
  // Few body marker names: a skeleton (BVH, ASF/AMC, JSON joints), mapped by virtual markers on its joints.
  if (count_body_markers(take.labels) < options.min_body_markers) {
    auto joints = map_joints_to_body(take);
    if (!joints) return joints.error();
    BodyMotion motion = std::move(*joints);
    if (release) release->positions = MatrixRX(), release->valid = ValidityRX();
    fit_upright_and_scale(motion, take.source_unit, false, take.mapping_override.scale);
    motion.positions = gaussian_smooth(std::move(motion.positions), options.smooth_sigma_s * take.fps);
    for (const auto& w : take.warnings) motion.warnings.push_back(w);
    return motion;
  }
  auto mapped = map_markers_to_body(take);
  if (!mapped) return mapped.error();
  if (release) release->positions = MatrixRX(), release->valid = ValidityRX();
  BodyMotion motion = std::move(mapped->motion);
  FilledPositions filled = fill_gaps(std::move(motion.positions), mapped->valid);
  motion.filled_share = filled.filled_share;
  const bool unit_stated = take.format == "c3d" || take.format == "trc" || take.format == "magnetic-csv";
  if (!filled.never_valid.empty())
    motion.warnings.push_back(std::to_string(filled.never_valid.size()) + " body markers are never visible");
  motion.positions = std::move(filled.positions);
  fit_upright_and_scale(motion, take.source_unit, unit_stated, take.mapping_override.scale);
  motion.positions = gaussian_smooth(std::move(motion.positions), options.smooth_sigma_s * take.fps);
  for (const auto& w : take.warnings) motion.warnings.push_back(w);
  return motion;
}

}  // namespace

Result<BodyMotion> prepare_body_motion(const Take& take, const PrepareOptions& options) {
  return prepare(take, options, nullptr);
}

Result<BodyMotion> prepare_body_motion(Take&& take, const PrepareOptions& options) {
  return prepare(take, options, &take);
}

}  // namespace keypose
