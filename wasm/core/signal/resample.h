// Band-limited resampling of a mono signal (windowed-sinc interpolation), used to bring music down to the
// analysis rate of the onset detector before the STFT: fewer samples, smaller FFTs, same beats.
#pragma once

#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct ResampleOptions {
  int zero_crossings = 8;  // half-length of the sinc kernel, in zero crossings of the lower of the two rates
  double cutoff = 0.95;    // low-pass edge as a share of the lower Nyquist frequency (anti-aliasing margin)
};

// samples: #input samples at audio.sample_rate -> round(#input · target_rate / sample_rate) samples at
// target_rate. Returns a copy when the rates agree; kInvalidArgument for non-positive rates, kEmptyInput for
// no samples.
Result<AudioSignal> resample(const AudioSignal& audio, double target_rate,
                             const ResampleOptions& options = {});

}  // namespace keypose
