#include "core/rhythm/beat_accents.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace keypose {
namespace {

// Zero mean, unit deviation (all zeros when the values do not vary).
std::vector<double> standardise(std::vector<double> x) {
  double mean = 0, sq = 0;
  for (double v : x) mean += v;
  mean /= x.size();
  for (double v : x) sq += (v - mean) * (v - mean);
  const double sd = std::sqrt(sq / x.size());
  for (double& v : x) v = sd > 0 ? (v - mean) / sd : 0;
  return x;
}

}  // namespace

Result<std::vector<double>> beat_accents(const OnsetCurve& onset, const std::vector<double>& beat_times,
                                         const BeatAccentOptions& options) {
  if (!(onset.frame_rate > 0))
    return make_error(ErrorCode::kInvalidArgument, "beat accents: the onset curve's rate must be positive");
  if (!(options.window_share > 0 && options.window_share <= 0.5) || !(options.upper_weight >= 0))
    return make_error(ErrorCode::kInvalidArgument,
                      "beat accents: need 0 < window_share <= 0.5 and upper_weight >= 0");
  const size_t n = beat_times.size();
  if (n < 2) return make_error(ErrorCode::kNotEnoughData, "beat accents: need at least two beats");
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(beat_times[i]) || beat_times[i] < 0 || (i > 0 && beat_times[i] <= beat_times[i - 1]))
      return make_error(ErrorCode::kInvalidArgument,
                        "beat accents: beat " + std::to_string(i + 1) + " is not after the one before");
  if (onset.values.empty())
    return make_error(ErrorCode::kEmptyInput, "beat accents: the onset curve is empty");

  const bool banded = onset.low_band.size() == onset.values.size();
  const int frames = static_cast<int>(onset.values.size());
  std::vector<double> low(n, 0.0), upper(n, 0.0), all(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    const double at = beat_times[i] - onset.start_s;  // the beat's time from the curve's frame 0
    const double before = i > 0 ? beat_times[i] - beat_times[i - 1] : beat_times[i + 1] - beat_times[i];
    const double after = i + 1 < n ? beat_times[i + 1] - beat_times[i] : before;
    const int a =
        std::max(0, static_cast<int>(std::floor((at - options.window_share * before) * onset.frame_rate)));
    const int b = std::min(
        frames - 1, static_cast<int>(std::ceil((at + options.window_share * after) * onset.frame_rate)));
    for (int t = a; t <= b; ++t) {
      all[i] = std::max(all[i], onset.values[t]);
      if (banded) {
        low[i] = std::max(low[i], onset.low_band[t]);
        upper[i] = std::max(upper[i], std::max(0.0, onset.values[t] - onset.low_band[t]));
      }
    }
  }
  if (!banded) return standardise(all);
  const std::vector<double> zl = standardise(low), zu = standardise(upper);
  std::vector<double> accents(n);
  for (size_t i = 0; i < n; ++i) accents[i] = zl[i] - options.upper_weight * zu[i];
  return accents;
}

}  // namespace keypose
