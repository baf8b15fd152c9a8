// The body-centred coordinate system per frame: origin at the waist centre, Z towards the head,
// Y the frontal direction, X = Y x Z (the performer's right).
#pragma once

#include "core/types.h"

namespace keypose {

struct BodyFrames {
  MatrixRX origin;    // #frames by 3, metres
  MatrixRX rotation;  // #frames by 9: the row-major 3x3 matrix whose columns are the X, Y, Z axes in global
                      // coordinates
};

// body_positions: #frames by 3·33 in body-model order (a body motion's floats, or doubles). Degenerate frames
// (coincident markers) keep the previous frame's axes (the global axes for the first frame). The frames are
// computed in double either way.
BodyFrames body_frames(const MatrixRXf& body_positions);
BodyFrames body_frames(const MatrixRX& body_positions);

// Positions expressed in each frame's body-centred system: #frames by 3·#markers, in double.
MatrixRX to_body_frame(const MatrixRXf& body_positions, const BodyFrames& frames);
MatrixRX to_body_frame(const MatrixRX& body_positions, const BodyFrames& frames);

}  // namespace keypose
