#include "core/signal/resample.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace keypose {
namespace {

template <int kFactor>
void split_phase(const float* __restrict src, long count, float* __restrict dst) {
  for (long q = 0; q < count; ++q) dst[q] = src[q * kFactor];
}

// out[j] = Σ_t fir[t] · x[j · factor + t − half] (zero outside the input), fir symmetric of length
// 2 · half + 1. Polyphase: the zero-padded input is split into `factor` phases, so tap t reads phase
// t % factor at offset t / factor, contiguous in j. Thirty-two outputs are summed at once in registers
// (Eigen's fixed-size packets; a dot product per output was a horizontal reduction per output), the two taps
// of each symmetric pair sharing one multiplication.
void decimate(const float* in, long n_in, int factor, const std::vector<float>& fir, float* out, long n_out) {
  const int half = static_cast<int>(fir.size()) / 2;
  constexpr int kLanes = 32;
  using Lanes = Eigen::Array<float, kLanes, 1>;
  // Blocks of outputs, so that the phases are small buffers reused (no song-sized copies to allocate).
  constexpr long kBlock = 4096;
  const long span = (2 * half) / factor + 1;  // phase samples beyond the block that its last output reads
  const long stride = kBlock + span;
  std::vector<float> buffer(factor * stride);
  std::vector<const float*> lo(half + 1), hi(half + 1);
  for (int k = 0; k <= half; ++k) {
    lo[k] = buffer.data() + ((half - k) % factor) * stride + (half - k) / factor;
    hi[k] = buffer.data() + ((half + k) % factor) * stride + (half + k) / factor;
  }
  const float centre = fir[half];
  for (long j0 = 0; j0 < n_out; j0 += kBlock) {
    const long count = std::min(kBlock, n_out - j0), len = count + span;
    for (int p = 0; p < factor; ++p) {
      // Phase p holds in[q · factor + p − half] where that is inside the input, else 0 (q from j0 on).
      const long q0 = std::max(0L, static_cast<long>((half - p + factor - 1) / factor));
      const long q1 = (n_in - 1 - p + half) / factor + 1;
      const long a = std::clamp(q0 - j0, 0L, len), b = std::clamp(q1 - j0, a, len);
      float* dst = buffer.data() + p * stride;
      const float* src = in + (j0 + a) * factor + p - half;
      std::fill(dst, dst + a, 0.0f);
      if (factor == 4)  // 44.1 and 48 kHz: a constant stride lets the compiler vectorise the gather
        split_phase<4>(src, b - a, dst + a);
      else
        for (long q = 0; q < b - a; ++q) dst[a + q] = src[q * factor];
      std::fill(dst + b, dst + len, 0.0f);
    }
    float* block_out = out + j0;
    long j = 0;
    for (; j + kLanes <= count; j += kLanes) {
      Lanes acc = centre * Eigen::Map<const Lanes>(lo[0] + j);
      for (int k = 1; k <= half; ++k)
        acc += fir[half + k] * (Eigen::Map<const Lanes>(lo[k] + j) + Eigen::Map<const Lanes>(hi[k] + j));
      Eigen::Map<Lanes>(block_out + j) = acc;
    }
    for (; j < count; ++j) {
      float acc = centre * lo[0][j];
      for (int k = 1; k <= half; ++k) acc += fir[half + k] * (lo[k][j] + hi[k][j]);
      block_out[j] = acc;
    }
  }
}

}  // namespace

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

  // Windowed sinc at a distance of x input samples.
  auto kernel = [&](double x) {
    if (x >= half_width) return 0.0f;
    const double arg = M_PI * x * scale;
    const double sinc = x == 0 ? 1.0 : std::sin(arg) / arg;
    const double hann = 0.5 + 0.5 * std::cos(M_PI * x / half_width);
    return static_cast<float>(scale * sinc * hann);
  };

  const long n_in = static_cast<long>(audio.samples.size());
  const long n_out = std::max(1L, std::lround(n_in * ratio));
  AudioSignal out;
  out.sample_rate = target_rate;
  out.samples.resize(n_out);
  const float* in = audio.samples.data();

  // Decimation by an integer factor (44.1 kHz -> 11025 Hz): every output sees the kernel at the same integer
  // offsets, so one precomputed FIR serves all.
  const double factor = audio.sample_rate / target_rate;
  const long integer_factor = std::lround(factor);
  if (integer_factor >= 2 && std::abs(factor - integer_factor) < 1e-9) {
    const int half = static_cast<int>(std::floor(half_width));
    std::vector<float> fir(2 * half + 1);
    for (int k = -half; k <= half; ++k) fir[k + half] = kernel(std::abs(k));
    decimate(in, n_in, static_cast<int>(integer_factor), fir, out.samples.data(), n_out);
    return out;
  }
  // Otherwise the kernel is tabulated finely and read with linear interpolation: no sin/cos per tap.
  constexpr int kTableSteps = 512;  // entries per input sample
  const int table_size = static_cast<int>(std::ceil(half_width * kTableSteps)) + 2;
  std::vector<float> table(table_size);
  for (int i = 0; i < table_size; ++i) table[i] = kernel(static_cast<double>(i) / kTableSteps);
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
