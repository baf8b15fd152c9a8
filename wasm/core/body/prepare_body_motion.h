// Take → BodyMotion: map onto the 33-marker body model, fill gaps, stand upright at human size
// (fit_upright_and_scale), smooth (the first arrows of the pipeline).
#pragma once

#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct PrepareOptions {
  double smooth_sigma_s = 0.01;  // Gaussian low-pass sigma in seconds (the method's noise filter); 0 = off
  int min_body_markers = 8;      // fewer body marker names than this: the take is read as a skeleton's joints
};

// take: #frames by 3·#markers (markers or joints). Result positions: #frames by 3·33.
Result<BodyMotion> prepare_body_motion(const Take& take, const PrepareOptions& options = {});

// The same, freeing take.positions and take.valid as soon as they are mapped (labels, fps and the file's
// facts stay): for callers that keep only the body motion of a long take.
Result<BodyMotion> prepare_body_motion(Take&& take, const PrepareOptions& options = {});

}  // namespace keypose
