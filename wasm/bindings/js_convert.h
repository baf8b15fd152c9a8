// The only code that knows embind: typed arrays in, plain objects of typed arrays out (copied, so JS owns
// them), {ok: true, ...} or {ok: false, error: {code, message}}.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <emscripten/val.h>

#include "core/result.h"
#include "core/types.h"

namespace keypose::bindings {

using emscripten::val;

inline val ok_object() {
  val out = val::object();
  out.set("ok", true);
  return out;
}

inline val error_object(const Error& error) {
  val e = val::object();
  e.set("code", std::string(error_code_name(error.code)));
  e.set("message", error.message);
  val out = val::object();
  out.set("ok", false);
  out.set("error", e);
  return out;
}

inline val invalid_argument(const std::string& message) {
  return error_object(make_error(ErrorCode::kInvalidArgument, message));
}

// A JS-owned copy of native memory (typed_memory_view, then slice).
template <typename T>
val copy_to_js(const T* data, std::size_t count) {
  return val(emscripten::typed_memory_view(count, data)).call<val>("slice");
}

template <typename T>
val copy_to_js(const std::vector<T>& v) {
  return copy_to_js(v.data(), v.size());
}

// Doubles to a Float32Array (positions, curves: what the views draw).
val float32_from(const double* data, std::size_t count);
inline val float32_from(const std::vector<double>& v) {
  return float32_from(v.data(), v.size());
}
inline val float32_from(const MatrixRX& m) {
  return float32_from(m.data(), static_cast<std::size_t>(m.size()));
}
val float64_from(const std::vector<double>& v);

val string_array(const std::vector<std::string>& strings);

bool is_typed_array(const val& v, const char* type);  // e.g. "Uint8Array"

// Copies a Uint8Array / Float32Array / Float64Array into a vector (one bulk copy).
std::vector<std::uint8_t> bytes_from(const val& u8);
std::vector<float> floats_from(const val& f32);
std::vector<double> doubles_from(const val& array);

// An option object's member, or the default when it is absent; wrong types give nullopt-like failure via
// ok=false.
double number_option(const val& options, const char* name, double fallback);
bool bool_option(const val& options, const char* name, bool fallback);
std::string string_option(const val& options, const char* name, const std::string& fallback);

// Body positions (Float32Array, #frames·99, metres) and a frame rate as a BodyMotion (all markers found), or
// an invalid_argument error that names `function_name` and what is wrong.
Result<BodyMotion> body_motion_from_js(const val& positions, const val& fps,
                                       const std::string& function_name);

val beat_grid_object(const BeatGrid& beats);
val body_motion_object(
    const BodyMotion& motion);  // positions Float32Array #frames·99, found, synthesized, ...

}  // namespace keypose::bindings
