// The options of one take of a large synthetic archive (`keypose synth-archive`): distinct dances, each one
// performer to its own music, so an index can be measured at scale without anyone's data.
#pragma once

#include <cstdint>

#include "core/synth/synth_options.h"

namespace keypose {

struct SynthArchiveOptions {
  double seconds = 60;     // each take lasts about this long (the beat count is whole, the tempo adjusted)
  double fps = 120;        // the method's Vicon rate
  std::uint64_t seed = 1;  // the archive's seed; take i draws from (seed, i)
  double sample_rate = 22050;  // the music's rate: the beat tracker analyses at 11025 Hz, so 22.05 kHz loses
                               // nothing it hears and halves the files
};

// Take `index` (0-based) of the archive: its own seed (so its performer's body, style, lead/lag and noise
// differ), one performer, a tempo drawn in 84..132 BPM with a drift of up to ±3 %, 4..8 keyposes per cycle
// (make_choreography's first n, so the dances differ in their figures), a keypose on every beat or every
// second beat, and as many cycles as fill options.seconds at that tempo (at least one); the tempo is then
// moved so that the take lasts options.seconds give or take a few hundredths of a second (the drift). Pure
// and deterministic: the same (options, index) give the same dance on every machine.
SynthOptions synth_archive_take_options(const SynthArchiveOptions& options, int index);

}  // namespace keypose
