// beatsFromMotion(positions, fps) → {ok, beats, curve: {values, rate}, meter}: the beat grid of a take
// without music, from its own motion (core/rhythm/beats_from_motion.h), the global energy it follows (for the
// timeline's lane in place of a music onset curve), and the meter of its stops
// (core/rhythm/meter_from_motion.h).
#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "core/keypose/compute_energy.h"
#include "core/rhythm/beats_from_motion.h"
#include "core/rhythm/meter_from_motion.h"

namespace keypose::bindings {
namespace {

val beats_from_motion_js(const val& positions, const val& fps) {
  auto motion = body_motion_from_js(positions, fps, "beatsFromMotion(positions, fps)");
  if (!motion) return error_object(motion.error());
  auto energy = compute_energy(*motion);
  if (!energy) return error_object(energy.error());
  auto beats = beats_from_motion(*energy);
  if (!beats) return error_object(beats.error());
  auto meter = meter_from_motion(*energy, beats->times_s);
  if (!meter) return error_object(meter.error());
  val curve = val::object();
  curve.set("values", float32_from(energy->global));
  curve.set("rate", energy->fps);
  val out = ok_object();
  out.set("beats", beat_grid_object(*beats));
  out.set("curve", curve);
  out.set("meter", meter_object(*meter));
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_beats_from_motion) {
  emscripten::function("beatsFromMotion", &keypose::bindings::beats_from_motion_js);
}
