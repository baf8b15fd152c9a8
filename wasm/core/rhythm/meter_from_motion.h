// The meter of a take without music, from its own motion (as beats_from_motion.h finds its beats): a beat's
// accent is how still the dancer is there, the complement of the global energy (max − F^G), so a bar's
// stronger stops stand out. The motion's pattern is weaker evidence than music's: measured on the
// dance-with-melody takes (tests/accuracy/test_meter_real.cpp), the clearest pattern was right for 6 of 11
// takes (both waltzes, 4 of 9 in four), always right at confidence 0.5 and above (W_3 0.52, W_5 0.86, R_5
// 0.95, T_5 0.83) and wrong only below it (0.25-0.41). So below 0.5 it is four, as most dances are counted (a
// threshold chosen on those 11 takes; there is no held-out set).
#pragma once

#include <vector>

#include "core/keypose/compute_energy.h"
#include "core/result.h"
#include "core/rhythm/estimate_meter.h"

namespace keypose {

inline MeterOptions motion_meter_options() {
  MeterOptions options;
  options.min_confidence = 0.5;
  return options;
}

// energy: the take's curves at energy.fps; beat_times: #beats in seconds. Errors as estimate_meter.
Result<Meter> meter_from_motion(const EnergyCurves& energy, const std::vector<double>& beat_times,
                                const MeterOptions& options = motion_meter_options());

}  // namespace keypose
