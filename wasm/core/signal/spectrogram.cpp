#include "core/signal/spectrogram.h"

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "core/signal/real_fft_power.h"

namespace keypose {

Result<Spectrogram> spectrogram(const AudioSignal& audio, const SpectrogramOptions& options) {
  const int n = options.window_size;
  const int hop = options.hop_size;
  if (n < 4 || n % 2 != 0 || hop < 1)
    return make_error(ErrorCode::kInvalidArgument,
                      "spectrogram: window_size must be even and >= 4, hop_size >= 1 (got " +
                          std::to_string(n) + ", " + std::to_string(hop) + ")");
  if (!(audio.sample_rate > 0))
    return make_error(ErrorCode::kInvalidArgument, "spectrogram: sample rate must be positive (got " +
                                                       std::to_string(audio.sample_rate) + ")");
  if (audio.samples.empty())
    return make_error(ErrorCode::kEmptyInput, "spectrogram: the audio has no samples");

  std::vector<float> window(n);
  double window_sum = 0;
  for (int i = 0; i < n; ++i) {
    window[i] = static_cast<float>(0.5 - 0.5 * std::cos(2 * M_PI * i / n));  // periodic Hann
    window_sum += window[i];
  }
  const float norm = static_cast<float>(1.0 / (window_sum * window_sum));

  const long n_samples = static_cast<long>(audio.samples.size());
  const int frames = static_cast<int>(1 + n_samples / hop);
  const int bins = n / 2 + 1;
  Spectrogram result;
  result.power.resize(frames, bins);
  result.frame_rate = audio.sample_rate / hop;
  result.bin_hz = audio.sample_rate / n;

  std::vector<float> frame(n);
  const float* x = audio.samples.data();
  auto fill_frame = [&](int t) {
    const long start = static_cast<long>(t) * hop - n / 2;
    if (start >= 0 && start + n <= n_samples) {
      for (int i = 0; i < n; ++i) frame[i] = x[start + i] * window[i];
      return;
    }
    for (int i = 0; i < n; ++i) {
      const long s = start + i;
      frame[i] = (s >= 0 && s < n_samples) ? x[s] * window[i] : 0.0f;
    }
  };
  // Power-of-two windows (the onset detector's) take the planned real FFT, several times cheaper than
  // Eigen's per call; other sizes stay on Eigen's.
  if (RealFftPower::is_supported(n)) {
    RealFftPower fft(n);
    for (int t = 0; t < frames; ++t) {
      fill_frame(t);
      fft.power(frame.data(), result.power.row(t).data(), norm);
    }
    return result;
  }
  Eigen::FFT<float> fft;
  fft.SetFlag(Eigen::FFT<float>::HalfSpectrum);
  std::vector<std::complex<float>> spectrum;
  for (int t = 0; t < frames; ++t) {
    fill_frame(t);
    fft.fwd(spectrum, frame);
    for (int k = 0; k < bins; ++k) result.power(t, k) = std::norm(spectrum[k]) * norm;
  }
  return result;
}

}  // namespace keypose
