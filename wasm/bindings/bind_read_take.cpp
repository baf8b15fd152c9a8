// readTake(bytes, fileName, companionBytes, companionName) → {ok, take: body motion + file facts}
#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/read_take.h"

namespace keypose::bindings {
namespace {

val read_take_js(const val& bytes, const val& file_name, const val& companion,
                 const val& /*companion_name*/) {
  if (!is_typed_array(bytes, "Uint8Array"))
    return invalid_argument("readTake(bytes, fileName): bytes must be a Uint8Array");
  if (!file_name.isString()) return invalid_argument("readTake(bytes, fileName): fileName must be a string");
  if (!companion.isUndefined() && !is_typed_array(companion, "Uint8Array"))
    return invalid_argument("readTake(..., companion): companion must be a Uint8Array");
  const std::vector<std::uint8_t> data = bytes_from(bytes);
  const std::vector<std::uint8_t> extra =
      companion.isUndefined() ? std::vector<std::uint8_t>{} : bytes_from(companion);
  auto take = read_take(data, file_name.as<std::string>(), extra);
  if (!take) return error_object(take.error());
  auto body = prepare_body_motion(*take);
  if (!body) return error_object(body.error());

  val t = body_motion_object(*body);
  t.set("name", take->subject);
  t.set("format", take->format);
  t.set("labels", string_array(take->labels));
  t.set("unit", take->source_unit);
  t.set("upAxis", std::string(1, take->source_up_axis));
  t.set("sourceMarkerCount", take->marker_count());
  val out = ok_object();
  out.set("take", t);
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_read_take) {
  emscripten::function("readTake", &keypose::bindings::read_take_js);
}
