#include "core/rhythm/beats_on_motion_clock.h"

namespace keypose {

BeatGrid beats_on_motion_clock(const BeatGrid& beats, double offset_s) {
  BeatGrid out = beats;
  out.times_s.clear();
  out.confidence.clear();
  for (std::size_t i = 0; i < beats.times_s.size(); ++i) {
    const double t = beats.times_s[i] - offset_s;
    if (t < 0) continue;
    out.times_s.push_back(t);
    out.confidence.push_back(i < beats.confidence.size() ? beats.confidence[i] : 1.0);
  }
  return out;
}

}  // namespace keypose
