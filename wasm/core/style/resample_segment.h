// The time normalisation of style analysis (dissertation 4.2.2) in one place: a segment's rows resampled
// linearly to another number of frames. style_vector uses it to bring every segment to the model's frames;
// the synthesis uses it again to give a model segment back its own length.
#pragma once

#include "core/types.h"

namespace keypose {

// rows: #frames (at least 2) by any width. Result: `frames` (at least 2) rows; row l is the segment at time
// l/(frames-1) of its duration, linearly interpolated between the two rows around it (the first and the
// last row are kept exactly). Asserts both counts.
MatrixRX resample_segment(const MatrixRX& rows, int frames);

}  // namespace keypose
