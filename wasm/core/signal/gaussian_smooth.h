// The method's Gaussian low-pass filter for marker noise, applied along time to every column.
#pragma once

#include "core/types.h"

namespace keypose {

// signal: #frames by #channels; sigma in frames (0 returns the input). The kernel is truncated at 3 sigma and
// renormalised at the ends, so a constant signal stays constant and no sample is pulled towards zero.
MatrixRX gaussian_smooth(const MatrixRX& signal, double sigma_frames);

}  // namespace keypose
