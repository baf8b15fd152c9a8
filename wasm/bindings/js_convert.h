// The only code that knows embind: typed arrays in, plain objects of typed arrays out (copied, so JS owns
// them), {ok: true, ...} or {ok: false, error: {code, message}}.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <emscripten/val.h>

#include "core/result.h"
#include "core/rhythm/estimate_meter.h"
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

// The declarative option reader. Each option is declared once, with its name, its type and its range; its
// target already holds the default (the core's options struct, from shared/defaults.json) and keeps it when
// the option is absent. A wrong type or an out-of-range value is an invalid_argument error that names the
// function, the option and what it got ("extractKeyposes: option globalPrime must be a number, got string
// \"3\""); the first one is kept and the rest of the declarations are skipped. The same declarations,
// run by a reporter, list the defaults (coreDefaults()).
struct Range {
  double min = -HUGE_VAL, max = HUGE_VAL;
  bool min_open = false;  // min itself excluded
  static Range any() { return {}; }
  static Range at_least(double min) { return {min, HUGE_VAL, false}; }
  static Range above(double min) { return {min, HUGE_VAL, true}; }
  static Range between(double min, double max) { return {min, max, false}; }
};

class OptionReader {
 public:
  // Reads `options` (undefined or null: every default) for the messages of `function_name`.
  OptionReader(const val& options, std::string function_name);
  // Writes every declared option's current value into `out` instead of reading.
  static OptionReader reporter(val out);

  OptionReader& number(const char* name, double& target, Range range = Range::any());
  template <typename I>  // int, std::uint64_t, ...: a whole number within I and what JS holds exactly (2^53)
  OptionReader& integer(const char* name, I& target, Range range = Range::any());
  OptionReader& boolean(const char* name, bool& target);
  OptionReader& text(const char* name, std::string& target);
  OptionReader& numbers(const char* name, std::vector<double>& target, Range range = Range::any());
  template <typename E>
  OptionReader& choice(const char* name, E& target, std::initializer_list<std::pair<const char*, E>> choices);

  bool ok() const { return !error_; }
  const Error& error() const { return *error_; }

 private:
  OptionReader() = default;
  // The member to read (undefined when absent, when reporting, or after an error).
  val member(const char* name) const;
  void fail(const char* name, const std::string& expected, const val& got);
  void fail_with(const std::string& what);
  bool in_range(const char* name, double v, const Range& range, const std::string& entry = "");
  void report(const char* name, const val& value) { out_.set(name, value); }
  // The whole number options[name] within range and within what the target type holds, or nullopt (absent,
  // or an error recorded).
  std::optional<double> whole_number(const char* name, const Range& range, const Range& holds);

  val options_ = val::undefined();
  val out_ = val::undefined();
  std::string function_name_;
  std::optional<Error> error_;
};

// How a JS value is named in a message: string "3", boolean true, null, an array, -1.
std::string describe_js(const val& v);

template <typename I>
OptionReader& OptionReader::integer(const char* name, I& target, Range range) {
  if (!out_.isUndefined()) {
    report(name, val(static_cast<double>(target)));
    return *this;
  }
  constexpr double kExact = 9007199254740991.0;  // 2^53 - 1
  const Range holds = Range::between(std::max(static_cast<double>(std::numeric_limits<I>::lowest()), -kExact),
                                     std::min(static_cast<double>(std::numeric_limits<I>::max()), kExact));
  if (const auto d = whole_number(name, range, holds)) target = static_cast<I>(*d);
  return *this;
}

template <typename E>
OptionReader& OptionReader::choice(const char* name, E& target,
                                   std::initializer_list<std::pair<const char*, E>> choices) {
  if (!out_.isUndefined()) {
    for (const auto& [label, value] : choices)
      if (value == target) report(name, val(std::string(label)));
    return *this;
  }
  const val v = member(name);
  if (v.isUndefined()) return *this;
  std::string list;
  for (const auto& [label, value] : choices)
    list += std::string(list.empty() ? "" : ", ") + "\"" + label + "\"";
  if (!v.isString()) {
    fail(name, "one of " + list, v);
    return *this;
  }
  for (const auto& [label, value] : choices)
    if (v.as<std::string>() == label) {
      target = value;
      return *this;
    }
  // A string is shown as it was written: "Mass", not string "Mass".
  fail_with(std::string("option ") + name + " must be one of " + list + ", got \"" + v.as<std::string>() +
            "\"");
  return *this;
}

// Body positions (Float32Array, #frames·99, metres) and a frame rate as a BodyMotion (all markers found;
// its positions are floats, copied in one piece), or an invalid_argument error that names `function_name`
// and what is wrong.
Result<BodyMotion> body_motion_from_js(const val& positions, const val& fps,
                                       const std::string& function_name);
// The same positions in double for the stages that keep them so (low-dimensional model, style segments),
// converted in blocks: the heap never holds a float copy of the whole take next to its doubles.
Result<MatrixRX> body_positions_from_js(const val& positions, const val& fps,
                                        const std::string& function_name);

val beat_grid_object(const BeatGrid& beats);
// {beatsPerBar, downbeatPhase, confidence, candidates: [{beatsPerBar, downbeatPhase, contrast}]}
val meter_object(const Meter& meter);
val body_motion_object(
    const BodyMotion& motion);  // positions Float32Array #frames·99, found, synthesized, ...

}  // namespace keypose::bindings
