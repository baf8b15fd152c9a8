// The keypose thresholds and weights of an options object ({globalPrime, globalHeight, globalDistanceS,
// globalIntervalS, localPrime, ..., weights: 'uniform'|'mass'}), absent members left at the method's
// defaults.
#pragma once

#include <emscripten/val.h>

#include "core/keypose/extract_keyposes.h"

namespace keypose::bindings {

KeyposeOptions keypose_options_from_js(const emscripten::val& options);

}  // namespace keypose::bindings
