// One motion segment as a sample of the style tensor (dissertation 4.2.2): normalised by vectorisation
// (lowdim/normalize_motion) and resampled to a common
// number of frames, so that segments of different durations and performers become one vector space.
#pragma once

#include <Eigen/Core>

#include "core/lowdim/normalize_motion.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct StyleVectorOptions {
  int frames = 24;  // frames per segment after resampling (the position mode is frames·99 long)
  // Each frame in its own body frame by default (posture only): the travel and turning within a segment
  // depend on where on the floor it is danced more than on who dances it (docs/style-method.md).
  NormalizeOptions normalize{NormalizeFrame::kEachFrame};
};

// body_positions: #frames by 3·33; the segment is rows start_frame..end_frame, both included. Result:
// frames·99 values, frame-major (frame l, marker m, axis a at l·99 + 3·m + a); frame l is the segment at
// time l/(frames-1) of its duration, linearly interpolated. kInvalidArgument for a range outside the take or
// shorter than two frames, or options.frames < 2; normalize_motion's errors otherwise.
Result<Eigen::VectorXd> style_vector(const MatrixRX& body_positions, int start_frame, int end_frame,
                                     const StyleVectorOptions& options = {});

}  // namespace keypose
