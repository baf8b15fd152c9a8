// The options that more than one binding takes, declared once for the OptionReader (js_convert.h): read by
// extractKeyposes, sweepThresholds and trackBeats, and reported by coreDefaults().
#pragma once

#include "bindings/js_convert.h"
#include "core/keypose/extract_keyposes.h"
#include "core/keypose/keypose_accuracy.h"
#include "core/rhythm/estimate_tempo.h"

namespace keypose::bindings {

// {globalPrime, globalHeight, globalDistanceS, globalIntervalS, localPrime, ..., weights: 'uniform'|'mass'}
void declare_keypose_options(OptionReader& options, KeyposeOptions& o);
// {minBpm, maxBpm, priorBpm, priorOctaves}
void declare_tempo_options(OptionReader& options, TempoOptions& o);
// {primes, heights, heightsAtBasePrime: arrays of thresholds, toleranceS}
void declare_sweep_options(OptionReader& options, SweepOptions& o);

}  // namespace keypose::bindings
