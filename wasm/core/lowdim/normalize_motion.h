// Normalisation by vectorisation (dissertation 3.2, eqs 3.1-3.3): every performer is mapped onto the
// predefined body of the body model (fixed limb lengths), level by level from the body centre, keeping each
// link's direction, so that pose vectors of different people become comparable.
#pragma once

#include "core/result.h"
#include "core/types.h"

namespace keypose {

enum class NormalizeFrame {
  // The method as written: the body-centre frame of the segment's first frame is made equal to the global
  // frame (origin at the waist centre, axes the body axes); later frames keep their travel and turning
  // relative to that frame.
  kSegmentStart,
  // Each frame in its own body-centred frame: posture only (travel and heading removed).
  kEachFrame,
};

struct NormalizeOptions {
  NormalizeFrame frame = NormalizeFrame::kSegmentStart;
};

// body_positions: #frames by 3·33 in body-model order (one segment: its first row sets the frame).
// Result: #frames by 3·33 where every marker lies exactly BodyMarker::limb_length from its parent (from the
// body centre for level one) along the original link direction. A link of zero length keeps the previous
// frame's direction (the rest pose's on the first frame). kEmptyInput without frames, kInvalidArgument for a
// wrong width or non-finite values.
Result<MatrixRX> normalize_motion(const MatrixRX& body_positions, const NormalizeOptions& options = {});

}  // namespace keypose
