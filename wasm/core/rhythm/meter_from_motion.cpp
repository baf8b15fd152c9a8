#include "core/rhythm/meter_from_motion.h"

#include <algorithm>

namespace keypose {

Result<Meter> meter_from_motion(const EnergyCurves& energy, const std::vector<double>& beat_times,
                                const MeterOptions& options) {
  if (energy.global.empty())
    return make_error(ErrorCode::kEmptyInput, "meter from motion: the take has no frames");
  OnsetCurve stillness;
  stillness.frame_rate = energy.fps;
  const double top = *std::max_element(energy.global.begin(), energy.global.end());
  for (double e : energy.global) stillness.values.push_back(top - e);
  return estimate_meter(stillness, beat_times, options);
}

}  // namespace keypose
