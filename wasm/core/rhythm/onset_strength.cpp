#include "core/rhythm/onset_strength.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/signal/resample.h"

namespace keypose {

namespace {

// GCC keeps the loop below scalar unless told that the FP exception flags do not matter (they do not here;
// the values are the same); clang, which builds the wasm, vectorises it as it is.
#if defined(__GNUC__) && !defined(__clang__)
#define KEYPOSE_VECTORISE_SELECTS __attribute__((optimize("no-trapping-math")))
#else
#define KEYPOSE_VECTORISE_SELECTS
#endif

// d(t,f) of one frame for bins [a, b], all with both neighbours (0 < a, b < #bins − 1), branch-free so
// that it vectorises: a bin that does not rise contributes (hi − PrevPow) · 0 = ±0.
KEYPOSE_VECTORISE_SELECTS void rises(const float* __restrict prev, const float* __restrict cur,
                                     const float* __restrict next, int a, int b, float* __restrict out) {
  for (int f = a; f <= b; ++f) {
    const float left = prev[f - 1], centre = prev[f], right = prev[f + 1], c = cur[f], n = next[f];
    // std::max and std::min spelt out (the attribute keeps them from being inlined).
    const float wider = centre < left ? left : centre;
    const float prev_pow = wider < right ? right : wider;
    const float lo = n < c ? n : c, hi = c < n ? n : c;
    out[f - a] = (hi - prev_pow) * static_cast<float>(lo >= prev_pow);
  }
}

// The same for any one bin, edges included.
float rise(const float* prev, const float* cur, const float* next, int f, int bins) {
  // PrevPow looks at the neighbouring bins too, so a tone gliding by one bin is not an onset.
  float prev_pow = prev[f];
  if (f > 0) prev_pow = std::max(prev_pow, prev[f - 1]);
  if (f + 1 < bins) prev_pow = std::max(prev_pow, prev[f + 1]);
  const float lo = std::min(cur[f], next[f]);
  return lo >= prev_pow ? std::max(cur[f], next[f]) - prev_pow : 0.0f;
}

}  // namespace

std::vector<double> onset_component(const MatrixRXf& power, int first_bin, int last_bin) {
  const int frames = static_cast<int>(power.rows());
  const int bins = static_cast<int>(power.cols());
  first_bin = std::max(first_bin, 0);
  last_bin = std::min(last_bin, bins - 1);
  std::vector<double> d(frames, 0.0);
  // Bins with both neighbours go through the vectorised rises(); the sum stays in double and in bin order,
  // and adding the zeros of the bins that did not rise changes nothing.
  const int inner_first = std::max(first_bin, 1), inner_last = std::min(last_bin, bins - 2);
  if (inner_first > inner_last) {
    for (int t = 1; t + 1 < frames; ++t) {
      double sum = 0;
      for (int f = first_bin; f <= last_bin; ++f)
        sum += rise(power.row(t - 1).data(), power.row(t).data(), power.row(t + 1).data(), f, bins);
      d[t] = sum;
    }
    return d;
  }
  // Four frames at a time: each frame's sum is one chain of dependent additions (the bin order is kept), so
  // four chains side by side do not wait on one another.
  constexpr int kFrames = 4;
  const int width = inner_last - inner_first + 1;
  std::vector<float> rows(static_cast<size_t>(kFrames) * width);
  for (int t0 = 1; t0 + 1 < frames; t0 += kFrames) {
    const int count = std::min(kFrames, frames - 1 - t0);
    double sums[kFrames] = {0, 0, 0, 0};
    for (int c = 0; c < count; ++c) {
      const int t = t0 + c;
      const float* prev = power.row(t - 1).data();
      const float* cur = power.row(t).data();
      const float* next = power.row(t + 1).data();
      for (int f = first_bin; f < inner_first; ++f) sums[c] += rise(prev, cur, next, f, bins);
      rises(prev, cur, next, inner_first, inner_last, rows.data() + static_cast<size_t>(c) * width);
    }
    const float* r = rows.data();
    if (count == kFrames) {
      double s0 = sums[0], s1 = sums[1], s2 = sums[2], s3 = sums[3];
      for (int f = 0; f < width; ++f) {
        s0 += r[f];
        s1 += r[width + f];
        s2 += r[2 * width + f];
        s3 += r[3 * width + f];
      }
      sums[0] = s0, sums[1] = s1, sums[2] = s2, sums[3] = s3;
    } else {
      for (int c = 0; c < count; ++c)
        for (int f = 0; f < width; ++f) sums[c] += r[static_cast<size_t>(c) * width + f];
    }
    for (int c = 0; c < count; ++c) {
      const int t = t0 + c;
      for (int f = inner_last + 1; f <= last_bin; ++f)
        sums[c] += rise(power.row(t - 1).data(), power.row(t).data(), power.row(t + 1).data(), f, bins);
      d[t] = sums[c];
    }
  }
  return d;
}

Result<OnsetCurve> onset_strength(const AudioSignal& audio, const OnsetStrengthOptions& options) {
  if (audio.samples.empty())
    return make_error(ErrorCode::kEmptyInput, "onset_strength: the audio has no samples");
  if (!(options.min_hz >= 0) || !(options.max_hz > options.min_hz) || !(options.log_gain >= 0) ||
      !std::isfinite(options.lead_s))
    return make_error(ErrorCode::kInvalidArgument,
                      "onset_strength: need 0 <= min_hz < max_hz, log_gain >= 0 and a finite lead_s");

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
  curve.start_s = options.lead_s;
  return curve;
}

}  // namespace keypose
