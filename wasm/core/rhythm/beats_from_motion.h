// A beat grid for a take without music: the beat tracker run on the motion itself.
#pragma once

#include "core/keypose/compute_energy.h"
#include "core/result.h"
#include "core/rhythm/track_beats.h"
#include "core/types.h"

namespace keypose {

// energy: the take's energy curves. The tracker follows peaks of its curve, and a dance's beats are where the
// motion stops, so it is given the complement of the global energy (max − F^G), not the energy itself.
// The grid's source is BeatSource::kMotion.
Result<BeatGrid> beats_from_motion(const EnergyCurves& energy, BeatTrackOptions options = {});

}  // namespace keypose
