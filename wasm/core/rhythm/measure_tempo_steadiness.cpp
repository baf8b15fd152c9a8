#include "core/rhythm/measure_tempo_steadiness.h"

#include <cmath>

namespace keypose {

double measure_tempo_steadiness(const std::vector<double>& curve, double curve_rate, double song_bpm,
                                const TempoOptions& tempo, const TempoSteadinessOptions& options) {
  const size_t window = static_cast<size_t>(std::round(options.window_s * curve_rate));
  const size_t hop = std::max<size_t>(1, static_cast<size_t>(std::round(options.hop_s * curve_rate)));
  if (!(song_bpm > 0) || window == 0 || curve.size() < 2 * window) return 1.0;
  int windows = 0, agree = 0;
  for (size_t start = 0; start + window <= curve.size(); start += hop) {
    const std::vector<double> part(curve.begin() + start, curve.begin() + start + window);
    const auto local = estimate_tempo(part, curve_rate, tempo);
    if (!local) continue;
    ++windows;
    const double ratio = local->bpm / song_bpm;
    for (double multiple : {1.0, 2.0, 3.0, 0.5, 1.0 / 3, 1.5, 2.0 / 3})
      if (std::abs(ratio / multiple - 1) <= options.tolerance) {
        ++agree;
        break;
      }
  }
  return windows ? static_cast<double>(agree) / windows : 1.0;
}

}  // namespace keypose
