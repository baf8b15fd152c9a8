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

std::string describe_js(const val& v) {
  if (v.isUndefined()) return "undefined";
  if (v.isNull()) return "null";
  if (v.isString()) return "string " + val::global("JSON").call<std::string>("stringify", v);
  if (v.isTrue() || v.isFalse()) return std::string("boolean ") + (v.isTrue() ? "true" : "false");
  if (v.isNumber()) return val::global("String")(v).as<std::string>();
  if (val::global("Array").call<bool>("isArray", v)) return "an array";
  if (val::global("ArrayBuffer").call<bool>("isView", v))
    return "a " + v["constructor"]["name"].as<std::string>();
  return "a " + v.typeOf().as<std::string>();
}

OptionReader::OptionReader(const val& options, std::string function_name)
    : options_(options), function_name_(std::move(function_name)) {
  if (!options.isUndefined() && !options.isNull() &&
      (options.typeOf().as<std::string>() != "object" || val::global("Array").call<bool>("isArray", options)))
    fail_with("options must be an object, got " + describe_js(options));
}

OptionReader OptionReader::reporter(val out) {
  OptionReader r;
  r.out_ = std::move(out);
  return r;
}

val OptionReader::member(const char* name) const {
  if (error_ || options_.isUndefined() || options_.isNull()) return val::undefined();
  return options_[name];
}

void OptionReader::fail_with(const std::string& what) {
  if (!error_) error_ = make_error(ErrorCode::kInvalidArgument, function_name_ + ": " + what);
}

void OptionReader::fail(const char* name, const std::string& expected, const val& got) {
  fail_with(std::string("option ") + name + " must be " + expected + ", got " + describe_js(got));
}

namespace {

std::string number_text(double v) {
  return val::global("String")(val(v)).as<std::string>();
}

std::string range_text(const Range& r) {
  const bool low = std::isfinite(r.min), high = std::isfinite(r.max);
  if (low && high) return "between " + number_text(r.min) + " and " + number_text(r.max);
  if (low) return (r.min_open ? "above " : "at least ") + number_text(r.min);
  if (high) return "at most " + number_text(r.max);
  return "finite";
}

bool within(double v, const Range& r) {
  return std::isfinite(v) && (r.min_open ? v > r.min : v >= r.min) && v <= r.max;
}

}  // namespace

bool OptionReader::in_range(const char* name, double v, const Range& range, const std::string& entry) {
  if (within(v, range)) return true;
  fail_with(std::string("option ") + name + entry + " must be " + range_text(range) + ", got " +
            number_text(v));
  return false;
}

OptionReader& OptionReader::number(const char* name, double& target, Range range) {
  if (!out_.isUndefined()) {
    report(name, val(target));
    return *this;
  }
  const val v = member(name);
  if (v.isUndefined()) return *this;
  if (!v.isNumber()) {
    fail(name, "a number", v);
    return *this;
  }
  if (in_range(name, v.as<double>(), range)) target = v.as<double>();
  return *this;
}

std::optional<double> OptionReader::whole_number(const char* name, const Range& range, const Range& holds) {
  const val v = member(name);
  if (v.isUndefined()) return std::nullopt;
  const double d = v.isNumber() ? v.as<double>() : 0;
  if (!v.isNumber() || !std::isfinite(d) || std::floor(d) != d) {
    fail(name, "a whole number", v);
    return std::nullopt;
  }
  if (!in_range(name, d, range) || !in_range(name, d, holds)) return std::nullopt;
  return d;
}

OptionReader& OptionReader::boolean(const char* name, bool& target) {
  if (!out_.isUndefined()) {
    report(name, val(target));
    return *this;
  }
  const val v = member(name);
  if (v.isUndefined()) return *this;
  if (!v.isTrue() && !v.isFalse()) {
    fail(name, "true or false", v);
    return *this;
  }
  target = v.isTrue();
  return *this;
}

OptionReader& OptionReader::text(const char* name, std::string& target) {
  if (!out_.isUndefined()) {
    report(name, val(target));
    return *this;
  }
  const val v = member(name);
  if (v.isUndefined()) return *this;
  if (!v.isString()) {
    fail(name, "a string", v);
    return *this;
  }
  target = v.as<std::string>();
  return *this;
}

OptionReader& OptionReader::numbers(const char* name, std::vector<double>& target, Range range) {
  if (!out_.isUndefined()) {
    report(name, float64_from(target));
    return *this;
  }
  const val v = member(name);
  if (v.isUndefined()) return *this;
  const bool typed = is_typed_array(v, "Float64Array") || is_typed_array(v, "Float32Array");
  if (!typed && !val::global("Array").call<bool>("isArray", v)) {
    fail(name, "an array of numbers", v);
    return *this;
  }
  std::vector<double> values;
  const int n = v["length"].as<int>();
  for (int i = 0; i < n; ++i) {
    const val entry = v[i];
    const std::string where = "[" + std::to_string(i) + "]";
    if (!entry.isNumber()) {
      fail_with(std::string("option ") + name + where + " must be a number, got " + describe_js(entry));
      return *this;
    }
    if (!in_range(name, entry.as<double>(), range, where)) return *this;
    values.push_back(entry.as<double>());
  }
  target = std::move(values);
  return *this;
}

namespace {

// The number of frames in body positions from JS (#frames·99 floats), or what is wrong with them.
Result<Eigen::Index> body_frame_count(const val& positions, const val& fps,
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
  return static_cast<Eigen::Index>(count / kColumns);
}

}  // namespace

Result<BodyMotion> body_motion_from_js(const val& positions, const val& fps,
                                       const std::string& function_name) {
  const auto frames = body_frame_count(positions, fps, function_name);
  if (!frames) return frames.error();
  BodyMotion motion;
  motion.fps = fps.as<double>();
  motion.positions.resize(*frames, 3 * kBodyMarkerCount);
  val(emscripten::typed_memory_view(static_cast<std::size_t>(motion.positions.size()),
                                    motion.positions.data()))
      .call<void>("set", positions);
  motion.found.setOnes(1, kBodyMarkerCount);
  motion.synthesized.setZero(1, kBodyMarkerCount);
  return motion;
}

Result<MatrixRX> body_positions_from_js(const val& positions, const val& fps,
                                        const std::string& function_name) {
  const auto frames = body_frame_count(positions, fps, function_name);
  if (!frames) return frames.error();
  MatrixRX out(*frames, 3 * kBodyMarkerCount);
  const std::size_t count = static_cast<std::size_t>(out.size());
  std::vector<float> block(std::min(count, kCopyBlock));
  for (std::size_t at = 0; at < count; at += kCopyBlock) {
    const std::size_t n = std::min(kCopyBlock, count - at);
    val(emscripten::typed_memory_view(n, block.data()))
        .call<void>("set", positions.call<val>("subarray", at, at + n));
    std::copy(block.begin(), block.begin() + n, out.data() + at);
  }
  return out;
}

val beat_grid_object(const BeatGrid& beats) {
  val out = val::object();
  out.set("times", float64_from(beats.times_s));
  out.set("confidence", float64_from(beats.confidence));
  out.set("tempoBpm", beats.tempo_bpm);
  out.set("source", std::string(beat_source_name(beats.source)));
  return out;
}

val meter_object(const Meter& meter) {
  val candidates = val::array();
  for (const MeterCandidate& c : meter.candidates) {
    val entry = val::object();
    entry.set("beatsPerBar", c.beats_per_bar);
    entry.set("downbeatPhase", c.downbeat_phase);
    entry.set("contrast", c.contrast);
    candidates.call<void>("push", entry);
  }
  val out = val::object();
  out.set("beatsPerBar", meter.beats_per_bar);
  out.set("downbeatPhase", meter.downbeat_phase);
  out.set("confidence", meter.confidence);
  out.set("candidates", candidates);
  return out;
}

val body_motion_object(const BodyMotion& motion) {
  val out = val::object();
  out.set("positions",
          copy_to_js(motion.positions.data(), static_cast<std::size_t>(motion.positions.size())));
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
