#include "core/signal/resample.h"

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace keypose {

Result<AudioSignal> resample(const AudioSignal& audio, double target_rate, const ResampleOptions& options) {
  if (!(audio.sample_rate > 0) || !(target_rate > 0) || !std::isfinite(target_rate))
    return make_error(ErrorCode::kInvalidArgument, "resample: sample rates must be positive (input " +
                                                       std::to_string(audio.sample_rate) + " Hz, target " +
                                                       std::to_string(target_rate) + " Hz)");
  if (audio.samples.empty()) return make_error(ErrorCode::kEmptyInput, "resample: the audio has no samples");
  if (options.zero_crossings < 1 || !(options.cutoff > 0 && options.cutoff <= 1))
    return make_error(ErrorCode::kInvalidArgument, "resample: zero_crossings must be >= 1, cutoff in (0, 1]");
  if (target_rate == audio.sample_rate) return audio;

  const double ratio = target_rate / audio.sample_rate;        // output samples per input sample
  const double scale = std::min(1.0, ratio) * options.cutoff;  // kernel cutoff in cycles per input sample·2
  const int zc = options.zero_crossings;
  const double half_width = zc / scale;  // kernel half-length in input samples

  // The kernel is tabulated finely and read with linear interpolation: no sin/cos per tap.
  constexpr int kTableSteps = 512;  // entries per input sample
  const int table_size = static_cast<int>(std::ceil(half_width * kTableSteps)) + 2;
  std::vector<float> table(table_size);
  for (int i = 0; i < table_size; ++i) {
    const double x = static_cast<double>(i) / kTableSteps;  // distance in input samples
    if (x >= half_width) {
      table[i] = 0;
      continue;
    }
    const double arg = M_PI * x * scale;
    const double sinc = x == 0 ? 1.0 : std::sin(arg) / arg;
    const double hann = 0.5 + 0.5 * std::cos(M_PI * x / half_width);
    table[i] = static_cast<float>(scale * sinc * hann);
  }

  const long n_in = static_cast<long>(audio.samples.size());
  const long n_out = std::max(1L, std::lround(n_in * ratio));
  AudioSignal out;
  out.sample_rate = target_rate;
  out.samples.resize(n_out);
  const float* in = audio.samples.data();

  // Decimation by an integer factor (44.1 kHz -> 11025 Hz): every output sees the kernel at the same integer
  // offsets, so one precomputed FIR serves all and the inner loop is a plain dot product.
  const double factor = audio.sample_rate / target_rate;
  const long integer_factor = std::lround(factor);
  if (integer_factor >= 2 && std::abs(factor - integer_factor) < 1e-9) {
    const int half = static_cast<int>(std::floor(half_width));
    std::vector<float> fir(2 * half + 1);
    for (int k = -half; k <= half; ++k) fir[k + half] = table[std::abs(k) * kTableSteps];
    for (long j = 0; j < n_out; ++j) {
      const long centre = j * integer_factor;
      const long first = std::max(0L, centre - half);
      const long last = std::min(n_in - 1, centre + half);
      const float* taps = fir.data() + (first - centre + half);
      // Eigen's dot product is vectorised (plain float loops are not without -ffast-math).
      out.samples[j] = Eigen::Map<const Eigen::VectorXf>(in + first, last - first + 1)
                           .dot(Eigen::Map<const Eigen::VectorXf>(taps, last - first + 1));
    }
    return out;
  }
  for (long j = 0; j < n_out; ++j) {
    const double centre = j / ratio;  // position in input samples
    const long first = std::max(0L, static_cast<long>(std::ceil(centre - half_width)));
    const long last = std::min(n_in - 1, static_cast<long>(std::floor(centre + half_width)));
    double acc = 0;
    for (long i = first; i <= last; ++i) {
      const double pos = std::abs(centre - i) * kTableSteps;
      const int k = static_cast<int>(pos);
      if (k + 1 >= table_size) continue;
      const float frac = static_cast<float>(pos - k);
      acc += in[i] * (table[k] + frac * (table[k + 1] - table[k]));
    }
    out.samples[j] = static_cast<float>(acc);
  }
  return out;
}

}  // namespace keypose
