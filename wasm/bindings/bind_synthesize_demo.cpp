// synthesizeDemo(options) → {ok, performers: [body motion + name], music: {samples, sampleRate}, beats,
// truthJson}
#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "core/body/prepare_body_motion.h"
#include "core/synth/synthesize_dance.h"
#include "core/synth/truth_json.h"

namespace keypose::bindings {
namespace {

val synthesize_demo(const val& options) {
  SynthOptions o;
  // The finer ranges (1..32 performers, ...) are synthesize_dance's, which names the option it refuses.
  OptionReader read(options, "synthesizeDemo");
  read.integer("performers", o.performers, Range::at_least(1))
      .integer("cycles", o.cycles, Range::at_least(1))
      .integer("keyposesPerCycle", o.keyposes_per_cycle, Range::at_least(1))
      .number("fps", o.fps, Range::above(0))
      .integer("seed", o.seed)
      .boolean("music", o.music);
  if (!read.ok()) return error_object(read.error());
  auto dance = synthesize_dance(o);
  if (!dance) return error_object(dance.error());

  val performers = val::array();
  for (const Take& take : dance->performers) {
    auto body = prepare_body_motion(take);
    if (!body) return error_object(body.error());
    val p = body_motion_object(*body);
    p.set("name", take.subject);
    p.set("format", take.format);
    p.set("labels", string_array(take.labels));
    performers.call<void>("push", p);
  }
  val music = val::object();
  music.set("samples", copy_to_js(dance->music.samples));
  music.set("sampleRate", dance->music.sample_rate);

  val out = ok_object();
  out.set("performers", performers);
  out.set("music", music);
  out.set("beats", beat_grid_object(dance->beats));
  out.set("truthJson", truth_json(*dance).dump());
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_synthesize_demo) {
  emscripten::function("synthesizeDemo", &keypose::bindings::synthesize_demo);
}
