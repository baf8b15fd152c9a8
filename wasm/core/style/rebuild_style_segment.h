// A model segment back as motion (issue 25): the style vector's time normalisation undone and the posture put
// back on the 33-marker body.
#pragma once

#include <Eigen/Core>

#include "core/result.h"
#include "core/types.h"

namespace keypose {

// vector: frames·99 values, frame-major (a style vector or a model's cell). Result: `frames` (at least 2) by
// 3·33, metres: the vector's frames resampled linearly over the segment's own duration (the inverse of
// style_vector's resampling: frame l of the vector lands at l·(frames-1)/(F-1)), then normalised again
// (normalize_motion, each frame in its own body frame) so that every link has the body model's length — a
// mean or a model cell shrinks links that turn. Travel and heading are not in the model (the style vector
// removes them), so the segment stands in its body frame at the origin. kInvalidArgument for a length that is
// not a multiple of 99 with at least two frames, frames < 2, or non-finite values.
Result<MatrixRX> rebuild_style_segment(const Eigen::VectorXd& vector, int frames);

}  // namespace keypose
