#include "core/rhythm/onset_strength.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/signal/resample.h"

namespace keypose {

std::vector<double> onset_component(const MatrixRXf& power, int first_bin, int last_bin) {
  const int frames = static_cast<int>(power.rows());
  const int bins = static_cast<int>(power.cols());
  first_bin = std::max(first_bin, 0);
  last_bin = std::min(last_bin, bins - 1);
  std::vector<double> d(frames, 0.0);
  for (int t = 1; t + 1 < frames; ++t) {
    const float* prev = power.row(t - 1).data();
    const float* cur = power.row(t).data();
    const float* next = power.row(t + 1).data();
    double sum = 0;
    for (int f = first_bin; f <= last_bin; ++f) {
      // PrevPow looks at the neighbouring bins too, so a tone gliding by one bin is not an onset.
      float prev_pow = prev[f];
      if (f > 0) prev_pow = std::max(prev_pow, prev[f - 1]);
      if (f + 1 < bins) prev_pow = std::max(prev_pow, prev[f + 1]);
      const float lo = std::min(cur[f], next[f]);
      if (lo >= prev_pow) sum += std::max(cur[f], next[f]) - prev_pow;
    }
    d[t] = sum;
  }
  return d;
}

Result<OnsetCurve> onset_strength(const AudioSignal& audio, const OnsetStrengthOptions& options) {
  if (audio.samples.empty())
    return make_error(ErrorCode::kEmptyInput, "onset_strength: the audio has no samples");
  if (!(options.min_hz >= 0) || !(options.max_hz > options.min_hz) || !(options.log_gain >= 0))
    return make_error(ErrorCode::kInvalidArgument,
                      "onset_strength: need 0 <= min_hz < max_hz and log_gain >= 0");

  const AudioSignal* input = &audio;
  AudioSignal resampled;
  // The rate actually used is the input rate over the nearest integer factor (44.1 kHz -> 11025 Hz,
  // 48 kHz -> 12 kHz): integer decimation is several times cheaper than arbitrary resampling.
  const double factor =
      options.analysis_rate_hz > 0 ? std::round(audio.sample_rate / options.analysis_rate_hz) : 1;
  if (factor >= 2) {
    auto r = resample(audio, audio.sample_rate / factor);
    if (!r) return r.error();
    resampled = std::move(r).value();
    input = &resampled;
  }
  auto spec = spectrogram(*input, {options.window_size, options.hop_size});
  if (!spec) return spec.error();
  MatrixRXf& p = spec->power;
  const int first_bin = static_cast<int>(std::ceil(options.min_hz / spec->bin_hz));
  const int last_bin =
      std::min(static_cast<int>(p.cols()) - 1, static_cast<int>(std::floor(options.max_hz / spec->bin_hz)));
  // Compress only the bins that count (and their neighbours for PrevPow).
  if (options.log_gain > 0) {
    const int a = std::max(0, first_bin - 1), b = std::min(static_cast<int>(p.cols()) - 1, last_bin + 1);
    // log(1 + x) in float: Eigen vectorises it (log1p and the double log call libm per bin).
    const float gain = static_cast<float>(options.log_gain);
    p.middleCols(a, b - a + 1).array() = (p.middleCols(a, b - a + 1).array() * gain + 1.0f).log();
  }
  OnsetCurve curve;
  curve.values = onset_component(p, first_bin, last_bin);
  const int low_last =
      std::min(last_bin, static_cast<int>(std::floor(options.low_band_max_hz / spec->bin_hz)));
  curve.low_band = onset_component(p, first_bin, low_last);
  curve.frame_rate = spec->frame_rate;
  return curve;
}

}  // namespace keypose
