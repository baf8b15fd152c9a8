// trackBeats(samples, sampleRate, options: {minBpm, maxBpm, priorBpm, priorOctaves}) → {ok, beats, onset:
// {values, rate, start}, meter: {beatsPerBar, downbeatPhase, confidence, candidates}} (onset value i at start
// + i / rate seconds, the beats' time base; the meter from the beats' accents, core/rhythm/estimate_meter.h)
#include <cmath>

#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "bindings/option_declarations.h"
#include "core/rhythm/estimate_meter.h"
#include "core/rhythm/track_beats.h"

namespace keypose::bindings {
namespace {

val track_beats_js(const val& samples, const val& sample_rate, const val& options) {
  if (!is_typed_array(samples, "Float32Array"))
    return invalid_argument("trackBeats(samples, sampleRate): samples must be a Float32Array of mono audio");
  if (!sample_rate.isNumber() || !(sample_rate.as<double>() > 0) || !std::isfinite(sample_rate.as<double>()))
    return invalid_argument("trackBeats(samples, sampleRate): sampleRate must be a positive number");
  AudioSignal audio{floats_from(samples), sample_rate.as<double>()};
  BeatTrackOptions o;
  OptionReader read(options, "trackBeats");
  declare_tempo_options(read, o.tempo);
  if (!read.ok()) return error_object(read.error());
  auto onset = onset_strength(audio, o.onset);
  if (!onset) return error_object(onset.error());
  auto beats = track_beats(*onset, o);  // the same path as native (it checks the off-beat bass band too)
  if (!beats) return error_object(beats.error());
  auto meter = estimate_meter(*onset, beats->times_s);
  if (!meter) return error_object(meter.error());
  val curve = val::object();
  curve.set("values", float32_from(onset->values));
  curve.set("rate", onset->frame_rate);
  curve.set("start", onset->start_s);
  val out = ok_object();
  out.set("beats", beat_grid_object(*beats));
  out.set("onset", curve);
  out.set("meter", meter_object(*meter));
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_track_beats) {
  emscripten::function("trackBeats", &keypose::bindings::track_beats_js);
}
