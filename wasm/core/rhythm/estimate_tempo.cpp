#include "core/rhythm/estimate_tempo.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include <unsupported/Eigen/FFT>

namespace keypose {
namespace {

// Autocorrelation for lags 0..max_lag via FFT, normalised by the overlap so long lags are not penalised.
std::vector<double> autocorrelation(const std::vector<double>& x, int max_lag) {
  const int n = static_cast<int>(x.size());
  int nfft = 1;
  while (nfft < 2 * n) nfft *= 2;
  std::vector<double> padded(nfft, 0.0);
  std::copy(x.begin(), x.end(), padded.begin());
  // Eigen's FFT keeps a plan (twiddles, factors) per size; the steadiness check asks for the same size a
  // dozen times per song, and making the plan (sines and cosines) cost about a quarter of each transform. The
  // plans are the same whoever made them, so one FFT object per thread serves every call.
  thread_local Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, padded);
  for (auto& c : spectrum) c = std::norm(c);
  std::vector<double> full;
  fft.inv(full, spectrum);
  std::vector<double> acf(max_lag + 1, 0.0);
  for (int lag = 0; lag <= max_lag && lag < n; ++lag) acf[lag] = full[lag] / (n - lag);
  return acf;
}

double at(const std::vector<double>& a, double lag) {
  if (lag < 0) return 0;
  const int i = static_cast<int>(lag);
  if (i + 1 >= static_cast<int>(a.size())) return i < static_cast<int>(a.size()) ? a[i] : 0;
  const double f = lag - i;
  return a[i] * (1 - f) + a[i + 1] * f;
}

}  // namespace

Result<TempoEstimate> estimate_tempo(const std::vector<double>& curve, double curve_rate,
                                     const TempoOptions& options) {
  if (!(curve_rate > 0))
    return make_error(ErrorCode::kInvalidArgument,
                      "estimate_tempo: curve rate must be positive (got " + std::to_string(curve_rate) + ")");
  if (!(options.min_bpm > 0) || !(options.max_bpm > options.min_bpm))
    return make_error(ErrorCode::kInvalidArgument, "estimate_tempo: need 0 < min_bpm < max_bpm (got " +
                                                       std::to_string(options.min_bpm) + ", " +
                                                       std::to_string(options.max_bpm) + ")");
  const double min_lag = 60.0 * curve_rate / options.max_bpm;
  const double max_lag = 60.0 * curve_rate / options.min_bpm;
  const int n = static_cast<int>(curve.size());
  if (n < 2 * max_lag + 2)
    return make_error(ErrorCode::kNotEnoughData, "estimate_tempo: " + std::to_string(n / curve_rate) +
                                                     " s of curve is too short for a " +
                                                     std::to_string(options.min_bpm) +
                                                     " BPM beat (needs two periods, " +
                                                     std::to_string(2 * 60.0 / options.min_bpm) + " s)");

  double mean = 0;
  for (double v : curve) mean += v;
  mean /= n;
  std::vector<double> centred(n);
  double energy = 0;
  for (int i = 0; i < n; ++i) {
    centred[i] = curve[i] - mean;
    energy += centred[i] * centred[i];
  }
  if (!(energy > 1e-12 * n) || !std::isfinite(energy))
    return make_error(ErrorCode::kNotEnoughData,
                      "estimate_tempo: the curve is constant (no onsets to correlate)");

  const int harmonics = options.harmonic_weight > 0 ? 3 : 1;
  const int acf_len = std::min(n - 1, static_cast<int>(std::ceil(max_lag * harmonics)) + 2);
  const std::vector<double> acf = autocorrelation(centred, acf_len);

  auto score = [&](double lag) {
    double s = at(acf, lag);
    if (options.harmonic_weight > 0)
      s += options.harmonic_weight * (at(acf, 2 * lag) + at(acf, 3 * lag) * 2.0 / 3.0);
    if (options.prior_octaves > 0) {
      const double octaves = std::log2(60.0 * curve_rate / lag / options.prior_bpm) / options.prior_octaves;
      s *= std::exp(-0.5 * octaves * octaves);
    }
    return s;
  };

  const int lo = std::max(1, static_cast<int>(std::floor(min_lag)));
  const int hi = static_cast<int>(std::ceil(max_lag));
  std::vector<double> s(hi + 2, -1e300);
  for (int lag = lo - 1; lag <= hi + 1; ++lag) s[lag] = lag >= 1 ? score(lag) : -1e300;

  std::vector<std::pair<double, double>> peaks;  // (score, lag)
  for (int lag = lo; lag <= hi; ++lag) {
    if (!(s[lag] >= s[lag - 1] && s[lag] > s[lag + 1])) continue;
    // Parabolic refinement: the true period falls between frames.
    const double a = s[lag - 1], b = s[lag], c = s[lag + 1];
    const double denom = a - 2 * b + c;
    double offset = denom < 0 ? 0.5 * (a - c) / denom : 0;
    offset = std::clamp(offset, -0.5, 0.5);
    const double refined = lag + offset;
    if (refined < min_lag || refined > max_lag) continue;
    peaks.push_back({std::max(b, score(refined)), refined});
  }
  if (peaks.empty() || !(peaks.front().first > -1e300))
    return make_error(ErrorCode::kNotEnoughData, "estimate_tempo: no periodicity between " +
                                                     std::to_string(options.min_bpm) + " and " +
                                                     std::to_string(options.max_bpm) + " BPM");
  std::sort(peaks.begin(), peaks.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  if (!(peaks.front().first > 0))
    return make_error(ErrorCode::kNotEnoughData, "estimate_tempo: the curve has no positive periodicity");

  TempoEstimate estimate;
  const double best = peaks.front().first;
  for (const auto& [value, lag] : peaks) {
    if (static_cast<int>(estimate.candidates.size()) >= std::max(1, options.max_candidates)) break;
    estimate.candidates.push_back({60.0 * curve_rate / lag, lag / curve_rate, value / best});
  }
  estimate.period_frames = peaks.front().second;
  estimate.bpm = estimate.candidates.front().bpm;
  return estimate;
}

}  // namespace keypose
