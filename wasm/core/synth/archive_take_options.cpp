#include "core/synth/archive_take_options.h"

#include <algorithm>
#include <cmath>

namespace keypose {

SynthOptions synth_archive_take_options(const SynthArchiveOptions& options, int index) {
  SynthRandom random(options.seed, 9000 + static_cast<std::uint64_t>(index));
  SynthOptions o;
  o.performers = 1;
  o.fps = options.fps;
  o.sample_rate = options.sample_rate;
  // One stream per take: every take's performer style, variation and noise differ (performer_style draws
  // from the seed).
  o.seed = random.next();
  o.keyposes_per_cycle = 4 + random.below(5);
  o.beats_per_keypose = 1 + random.below(2);
  const double bpm = random.uniform(84, 132);
  const double drift = random.uniform(-0.03, 0.03);
  // duration = first_beat_s + (beats − 1) intervals + 1 s (synthesize_dance), beats = lead + cycles·n·bpk +
  // tail + 1.
  const double span_s = std::max(1.0, options.seconds - o.first_beat_s - 1.0);
  const int per_cycle_beats = o.keyposes_per_cycle * o.beats_per_keypose;
  const double fitting = (span_s * bpm / 60 - o.lead_in_beats - o.tail_beats) / per_cycle_beats;
  o.cycles = std::clamp(static_cast<int>(std::lround(fitting)), 1, 64);
  const int intervals = o.lead_in_beats + o.cycles * per_cycle_beats + o.tail_beats;
  const double mean_bpm = std::clamp(intervals * 60.0 / span_s, 30.0 / (1 - drift), 300.0 / (1 + drift));
  o.start_bpm = mean_bpm * (1 - drift);
  o.end_bpm = mean_bpm * (1 + drift);
  return o;
}

}  // namespace keypose
