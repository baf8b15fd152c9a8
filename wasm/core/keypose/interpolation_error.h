// The compression check: how well the keyposes alone rebuild the motion, against as many evenly spaced poses.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct InterpolationError {
  int pose_count = 0;     // distinct keyposes used (the uniform rebuild uses as many)
  double keypose_mm = 0;  // mean over frames and markers of the distance to the rebuilt marker, mm
  double uniform_mm = 0;  // the same for evenly spaced poses
};

// positions: #frames by 3·#markers, metres (a body motion's floats, or doubles; the errors in double). The
// motion is rebuilt by linear interpolation between the poses at keypose_frames, and separately between
// pose_count evenly spaced frames; both rebuilds also keep the first and last frame (so the ends are not
// extrapolated) and are scored over every frame. Frames outside the take, or repeated, are ignored.
// kEmptyInput for fewer than 2 frames, kNotEnoughData for no keyposes.
Result<InterpolationError> interpolation_error(const MatrixRX& positions,
                                               const std::vector<int>& keypose_frames);
Result<InterpolationError> interpolation_error(const MatrixRXf& positions,
                                               const std::vector<int>& keypose_frames);

}  // namespace keypose
