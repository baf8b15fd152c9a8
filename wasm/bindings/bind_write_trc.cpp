// writeTrc(positions, fps) → {ok, text}: body positions (#frames·99, metres, Z up, body-model order) as TRC
// text with the body model's marker names (for exporting a low-dimensional motion).
#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "core/body/body_model.h"
#include "core/io/write_trc.h"

namespace keypose::bindings {
namespace {

val write_trc_js(const val& positions, const val& fps) {
  auto motion = body_motion_from_js(positions, fps, "writeTrc(positions, fps)");
  if (!motion) return error_object(motion.error());
  Take take;
  take.fps = motion->fps;
  take.positions = std::move(motion->positions);  // floats from the Float32Array
  for (const BodyMarker& m : body_model().markers) take.labels.push_back(m.name);
  take.format = "trc";
  take.subject = "low-dimensional-motion";
  val out = ok_object();
  out.set("text", write_trc(take));
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_write_trc) {
  emscripten::function("writeTrc", &keypose::bindings::write_trc_js);
}
