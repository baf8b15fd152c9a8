// The method's Gaussian low-pass filter for marker noise, applied along time to every column.
#pragma once

#include "core/types.h"

namespace keypose {

// signal: #frames by #channels; sigma in frames (0 returns the input). The kernel is truncated at 3 sigma and
// renormalised at the ends, so a constant signal stays constant and no sample is pulled towards zero.
// signal is taken by value: move it in and it is smoothed in place (radius + 1 rows of scratch). The float
// version (a body motion's positions) sums in double and rounds each sample once.
MatrixRX gaussian_smooth(MatrixRX signal, double sigma_frames);
MatrixRXf gaussian_smooth(MatrixRXf signal, double sigma_frames);

}  // namespace keypose
