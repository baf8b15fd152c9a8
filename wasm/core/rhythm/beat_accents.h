// How strongly each beat is accented, from the onset curve around it: the raw material of the meter
// (estimate_meter.h). A bar's first beat carries the bass note and the chord change, its other beats the
// chords and the backbeat snare, so the bass band's onsets count for the accent and the upper band's against.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/rhythm/onset_strength.h"

namespace keypose {

struct BeatAccentOptions {
  // Each beat's onset is the curve's maximum within ± this share of the interval to its neighbours.
  double window_share = 0.15;
  // accent = z(bass-band onset) − upper_weight · z(upper-band onset), z over the beats (zero mean, unit
  // deviation); the upper band is the whole curve minus the bass band. Used only when onset.low_band has as
  // many frames as onset.values; otherwise the accent is z(onset.values) (e.g. a motion curve).
  // Measured on the annotated files (tests/accuracy/test_meter_real.cpp): 0.5 and 1 took the 3/4 guitar for
  // 4/4 or put its downbeat on beat 3, 0 keeps both waltzes and the guitar right: 0, the bass alone.
  double upper_weight = 0;
};

// onset: #frames at onset.frame_rate, frame t at onset.start_s + t / frame_rate; beat_times: #beats in
// seconds, increasing. Returns #beats accents (zero mean over the beats). kInvalidArgument for a bad rate,
// window or times; kNotEnoughData for fewer than two beats.
Result<std::vector<double>> beat_accents(const OnsetCurve& onset, const std::vector<double>& beat_times,
                                         const BeatAccentOptions& options = {});

}  // namespace keypose
