// Short-time power spectrum of a mono signal (Hann window, Eigen's FFT).
#pragma once

#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct SpectrogramOptions {
  int window_size = 1024;  // samples per frame (a power of two keeps the FFT fast)
  int hop_size = 256;      // samples between frame centres
};

// Single precision: a 4-minute song is 20k frames, and float halves the memory (wasm heap) at no cost in
// accuracy.
using MatrixRXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Spectrogram {
  // #frames by (window_size/2 + 1): |X(f)|² / (Σ w)², so a sine of amplitude a peaks at a²/4 whatever the
  // window size.
  MatrixRXf power;
  double frame_rate = 0;  // frames per second (sample_rate / hop_size)
  double bin_hz = 0;      // frequency of bin k is k · bin_hz
  // Frame t is centred on sample t · hop_size (zero padded outside the signal), i.e. at t / frame_rate
  // seconds.
  int frame_count() const { return static_cast<int>(power.rows()); }
};

// #frames = 1 + #samples / hop_size. kEmptyInput without samples; kInvalidArgument for a bad rate or sizes.
Result<Spectrogram> spectrogram(const AudioSignal& audio, const SpectrogramOptions& options = {});

}  // namespace keypose
