#include "bindings/js_convert.h"

#include <algorithm>
#include <cmath>

#include <emscripten/bind.h>

#include "core/body/body_model.h"

namespace keypose::bindings {

// Converted and copied in blocks, so the heap never holds a Float32 copy of a whole take.
constexpr std::size_t kCopyBlock = 1 << 16;

val float32_from(const double* data, std::size_t count) {
  val out = val::global("Float32Array").new_(count);
  std::vector<float> block(std::min(count, kCopyBlock));
  for (std::size_t at = 0; at < count; at += kCopyBlock) {
    const std::size_t n = std::min(kCopyBlock, count - at);
    std::copy(data + at, data + at + n, block.begin());
    out.call<void>("set", val(emscripten::typed_memory_view(n, block.data())), at);
  }
  return out;
}

val float64_from(const std::vector<double>& v) {
  return copy_to_js(v);
}

val string_array(const std::vector<std::string>& strings) {
  val out = val::array();
  for (const auto& s : strings) out.call<void>("push", s);
  return out;
}

bool is_typed_array(const val& v, const char* type) {
  return v.instanceof (val::global(type));
}

std::vector<std::uint8_t> bytes_from(const val& u8) {
  return emscripten::convertJSArrayToNumberVector<std::uint8_t>(u8);
}
std::vector<float> floats_from(const val& f32) {
  return emscripten::convertJSArrayToNumberVector<float>(f32);
}
std::vector<double> doubles_from(const val& array) {
  return emscripten::convertJSArrayToNumberVector<double>(array);
}

double number_option(const val& options, const char* name, double fallback) {
  if (options.isUndefined() || options.isNull()) return fallback;
  const val v = options[name];
  return v.isNumber() ? v.as<double>() : fallback;
}

bool bool_option(const val& options, const char* name, bool fallback) {
  if (options.isUndefined() || options.isNull()) return fallback;
  const val v = options[name];
  return v.isTrue() ? true : v.isFalse() ? false : fallback;
}

std::string string_option(const val& options, const char* name, const std::string& fallback) {
  if (options.isUndefined() || options.isNull()) return fallback;
  const val v = options[name];
  return v.isString() ? v.as<std::string>() : fallback;
}

Result<BodyMotion> body_motion_from_js(const val& positions, const val& fps,
                                       const std::string& function_name) {
  if (!is_typed_array(positions, "Float32Array"))
    return make_error(ErrorCode::kInvalidArgument,
                      function_name + ": positions must be a Float32Array (#frames·33·3)");
  if (!fps.isNumber() || !(fps.as<double>() > 0) || !std::isfinite(fps.as<double>()))
    return make_error(ErrorCode::kInvalidArgument, function_name + ": fps must be a positive number");
  const std::size_t count = positions["length"].as<std::size_t>();
  constexpr int kColumns = 3 * kBodyMarkerCount;
  if (count == 0 || count % kColumns != 0)
    return make_error(
        ErrorCode::kInvalidArgument,
        function_name + ": positions must hold whole frames of 33 markers (a multiple of 99 values)");
  BodyMotion motion;
  motion.fps = fps.as<double>();
  // Converted in blocks: the heap never holds a Float32 copy of the whole take next to its doubles.
  motion.positions.resize(static_cast<Eigen::Index>(count / kColumns), kColumns);
  std::vector<float> block(std::min(count, kCopyBlock));
  for (std::size_t at = 0; at < count; at += kCopyBlock) {
    const std::size_t n = std::min(kCopyBlock, count - at);
    val(emscripten::typed_memory_view(n, block.data()))
        .call<void>("set", positions.call<val>("subarray", at, at + n));
    std::copy(block.begin(), block.begin() + n, motion.positions.data() + at);
  }
  motion.found.setOnes(1, kBodyMarkerCount);
  motion.synthesized.setZero(1, kBodyMarkerCount);
  return motion;
}

val beat_grid_object(const BeatGrid& beats) {
  val out = val::object();
  out.set("times", float64_from(beats.times_s));
  out.set("confidence", float64_from(beats.confidence));
  out.set("tempoBpm", beats.tempo_bpm);
  out.set("source", std::string(beat_source_name(beats.source)));
  return out;
}

val body_motion_object(const BodyMotion& motion) {
  val out = val::object();
  out.set("positions", float32_from(motion.positions));
  out.set("frameCount", static_cast<int>(motion.positions.rows()));
  out.set("fps", motion.fps);
  out.set("found", copy_to_js(motion.found.data(), static_cast<std::size_t>(motion.found.size())));
  out.set("synthesized",
          copy_to_js(motion.synthesized.data(), static_cast<std::size_t>(motion.synthesized.size())));
  out.set("filledShare", motion.filled_share);
  out.set("warnings", string_array(motion.warnings));
  return out;
}

}  // namespace keypose::bindings
