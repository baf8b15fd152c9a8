// AudioSignal → a RIFF/WAVE file: 16-bit PCM, mono, little-endian (the 44-byte canonical header, then the
// data).
#pragma once

#include <cstdint>
#include <vector>

#include "core/types.h"

namespace keypose {

// Samples are clipped to [-1, 1] and scaled by 32767 (rounded); NaN becomes 0. The sample rate is rounded to
// an integer (0 when the signal has none). Signals too long for a RIFF size field (over 2^31 bytes) are cut
// there.
std::vector<std::uint8_t> write_wav(const AudioSignal& audio);

}  // namespace keypose
