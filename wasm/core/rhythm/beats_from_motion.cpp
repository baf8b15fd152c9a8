#include "core/rhythm/beats_from_motion.h"

#include <algorithm>

namespace keypose {

Result<BeatGrid> beats_from_motion(const EnergyCurves& energy, BeatTrackOptions options) {
  if (energy.global.empty())
    return make_error(ErrorCode::kEmptyInput, "beats from motion: the take has no frames");
  const double top = *std::max_element(energy.global.begin(), energy.global.end());
  std::vector<double> stillness;
  stillness.reserve(energy.global.size());
  for (double e : energy.global) stillness.push_back(top - e);
  options.source = BeatSource::kMotion;
  return track_beats_in_curve(stillness, energy.fps, options);
}

}  // namespace keypose
