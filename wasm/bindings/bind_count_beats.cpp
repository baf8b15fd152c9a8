// countBeats(beatCount, {beatsPerBar, downbeatPhase}) → {ok, bars: Int32Array, counts: Int32Array}: each beat
// as the dancers count it, bar and count (core/rhythm/count_beats.h), for the timeline, the strip and the
// exports.
#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "core/rhythm/count_beats.h"

namespace keypose::bindings {
namespace {

val count_beats_js(const val& beat_count, const val& options) {
  if (!beat_count.isNumber() || !(beat_count.as<double>() >= 0) || beat_count.as<double>() > 1e7 ||
      beat_count.as<double>() != static_cast<double>(beat_count.as<int>()))
    return invalid_argument("countBeats(beatCount, options): beatCount must be a whole number from 0 to 1e7");
  int beats_per_bar = 4, downbeat_phase = 0;
  OptionReader read(options, "countBeats");
  read.integer("beatsPerBar", beats_per_bar, Range::between(1, 12))
      .integer("downbeatPhase", downbeat_phase, Range::between(0, 11));
  if (!read.ok()) return error_object(read.error());
  auto counts = count_beats(beat_count.as<int>(), beats_per_bar, downbeat_phase);
  if (!counts) return error_object(counts.error());
  val out = ok_object();
  out.set("bars", copy_to_js(counts->bars));
  out.set("counts", copy_to_js(counts->counts));
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_count_beats) {
  emscripten::function("countBeats", &keypose::bindings::count_beats_js);
}
