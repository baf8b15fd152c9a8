#include "core/rhythm/estimate_meter.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace keypose {
namespace {

// Welch's t of the accents at indices ≡ phase (mod m) against all others. The standard error has a floor of
// 1e-3 of the accents' deviation, so that a noiseless pattern gives a large t instead of 0 / 0.
double phase_contrast(const std::vector<double>& a, int m, int phase, double floor_variance) {
  double s1 = 0, q1 = 0, s0 = 0, q0 = 0;
  int n1 = 0, n0 = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (static_cast<int>(i % m) == phase) {
      s1 += a[i], q1 += a[i] * a[i], ++n1;
    } else {
      s0 += a[i], q0 += a[i] * a[i], ++n0;
    }
  }
  if (n1 < 2 || n0 < 2) return 0;
  const double m1 = s1 / n1, m0 = s0 / n0;
  const double v1 = std::max(0.0, (q1 - n1 * m1 * m1) / (n1 - 1)),
               v0 = std::max(0.0, (q0 - n0 * m0 * m0) / (n0 - 1));
  const double se = std::sqrt(v1 / n1 + v0 / n0 + floor_variance);
  return se > 0 ? (m1 - m0) / se : 0;
}

}  // namespace

Result<Meter> estimate_meter(const std::vector<double>& accents, const MeterOptions& options) {
  if (options.candidates.empty() || options.min_bars < 1 || !(options.min_confidence >= 0) ||
      options.default_beats_per_bar < 1 || options.default_beats_per_bar > 12 ||
      options.fixed_beats_per_bar < 0 || options.fixed_beats_per_bar > 12)
    return make_error(
        ErrorCode::kInvalidArgument,
        "estimate meter: need candidates, min_bars >= 1, min_confidence >= 0, default_beats_per_bar and "
        "fixed_beats_per_bar in [1, 12] (fixed 0: estimated)");
  if (options.fixed_beats_per_bar == 1) return Meter{1, 0, 1, {}};  // every beat a bar of its own
  if (options.fixed_beats_per_bar > 0) {
    MeterOptions fixed = options;
    fixed.candidates = {options.fixed_beats_per_bar};
    fixed.default_beats_per_bar = options.fixed_beats_per_bar;
    fixed.fixed_beats_per_bar = 0;
    return estimate_meter(accents, fixed);
  }
  for (int m : options.candidates)
    if (m < 2 || m > 12)
      return make_error(ErrorCode::kInvalidArgument,
                        "estimate meter: a bar length must be 2 to 12 beats (got " + std::to_string(m) + ")");
  for (size_t i = 0; i < accents.size(); ++i)
    if (!std::isfinite(accents[i]))
      return make_error(ErrorCode::kInvalidArgument,
                        "estimate meter: the accent of beat " + std::to_string(i + 1) + " is not finite");

  double mean = 0, sq = 0;
  for (double v : accents) mean += v;
  mean /= std::max<size_t>(1, accents.size());
  for (double v : accents) sq += (v - mean) * (v - mean);
  const double floor_variance = 1e-6 * sq / std::max<size_t>(1, accents.size());

  Meter meter;
  meter.beats_per_bar = options.default_beats_per_bar;
  for (int m : options.candidates) {
    if (static_cast<int>(accents.size()) < options.min_bars * m) continue;
    MeterCandidate best{m, 0, -1e300};
    for (int p = 0; p < m; ++p) {
      const double t = phase_contrast(accents, m, p, floor_variance);
      if (t > best.contrast) best = {m, p, t};
    }
    meter.candidates.push_back(best);
  }
  if (meter.candidates.empty()) return meter;
  std::sort(meter.candidates.begin(), meter.candidates.end(),
            [](const MeterCandidate& x, const MeterCandidate& y) { return x.contrast > y.contrast; });
  auto find = [&](int m) {
    return std::find_if(meter.candidates.begin(), meter.candidates.end(),
                        [m](const MeterCandidate& c) { return c.beats_per_bar == m; });
  };
  const MeterCandidate best = meter.candidates.front();
  MeterCandidate chosen = best;
  // A duple pattern is counted in fours, its downbeat on four's best phase.
  if (best.beats_per_bar == 2 && options.duple_in_fours && find(4) != meter.candidates.end())
    chosen = *find(4);
  const auto duple = [](int m) { return m == 2 || m == 4; };
  double other = 0;  // the clearest pattern of another kind (triple against duple)
  for (const MeterCandidate& c : meter.candidates)
    if (duple(c.beats_per_bar) != duple(best.beats_per_bar) ||
        (!duple(c.beats_per_bar) && c.beats_per_bar != best.beats_per_bar))
      other = std::max(other, c.contrast);
  meter.confidence = best.contrast > 0 ? std::clamp(1 - std::max(0.0, other) / best.contrast, 0.0, 1.0) : 0;
  if (meter.confidence < options.min_confidence) {
    const auto fallback = find(options.default_beats_per_bar);
    chosen =
        fallback != meter.candidates.end() ? *fallback : MeterCandidate{options.default_beats_per_bar, 0, 0};
  }
  meter.beats_per_bar = chosen.beats_per_bar;
  meter.downbeat_phase = chosen.downbeat_phase;
  return meter;
}

Result<Meter> estimate_meter(const OnsetCurve& onset, const std::vector<double>& beat_times,
                             const MeterOptions& options) {
  auto accents = beat_accents(onset, beat_times, options.accents);
  if (!accents) return accents.error();
  return estimate_meter(*accents, options);
}

}  // namespace keypose
