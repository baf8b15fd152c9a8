// readTake(bytes, fileName, companion) → {ok, take: body motion + file facts}; companion: the ASF's bytes for
// an AMC (a Uint8Array), else undefined or empty
//
// Memory: the file's bytes are released as soon as the take is parsed, the body motion (floats, smaller than
// the file for any marker take) is then made in the place they left, and a take whose preparation would need
// more heap than kHeapBudgetBytes is refused with too_large (naming its size) before prepare_body_motion
// allocates it, so a long take never ends in an out-of-memory abort (tests/wasm/memory.test.mjs measures the
// peak).
#include <cmath>
#include <cstdio>
#include <string>

#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "core/body/body_model.h"
#include "core/body/label_markers_by_geometry.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/read_take.h"

namespace keypose::bindings {
namespace {

// Half of the module's 4 GB maximum: the later stages (keyposes, low-dimensional model) need heap too, and a
// browser tab may fail to grow its memory well before 4 GB.
constexpr double kHeapBudgetBytes = 2.0 * 1024 * 1024 * 1024;
// Files above this are refused unread: the bytes and the take's floats are held together, and an integer
// C3D's take is 1.6 times its file (8 bytes a sample become 13) with its body motion (floats) as big again
// above them, so preparing it could not stay within the budget. (A float C3D this big, about 110 minutes of
// 41 markers at 120 fps, would need about 1.8 times its size: the limit is kept at a round quarter.)
constexpr double kMaxFileBytes = kHeapBudgetBytes / 4;

std::string megabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f MB", std::ceil(bytes / (1024.0 * 1024.0)));
  return text;
}

double take_bytes(const Take& take) {
  return static_cast<double>(take.positions.size()) * sizeof(float) + static_cast<double>(take.valid.size());
}

// The heap's high-water mark while a take read from file_bytes is prepared: the take (floats and validity)
// above the file's bytes while it is read; the file's bytes are then freed (wasm memory never shrinks, so
// they stay a hole in the heap), and the mapped 33-marker positions in floats with their validity (gaps are
// filled and smoothed in place, and the take is freed once mapped) fill that hole when they fit in it, else
// grow above the take. Measured: see memory.test.mjs (30 minutes at 120 fps with 41 markers).
double prepare_peak_bytes(const Take& take, double file_bytes) {
  const double frames = take.frame_count();
  const double body_bytes = frames * kBodyMarkerCount * (3 * sizeof(float) + 1);
  return file_bytes + take_bytes(take) + (body_bytes > file_bytes ? body_bytes : 0);
}

Error too_large(const std::string& what, double needed) {
  return make_error(ErrorCode::kTooLarge, "readTake: " + what + " needs about " + megabytes(needed) +
                                              " of memory, more than the " + megabytes(kHeapBudgetBytes) +
                                              " Keypose Studio allows; open a shorter excerpt of the take");
}

double byte_length(const val& bytes, const val& companion) {
  return bytes["length"].as<double>() + (companion.isUndefined() ? 0.0 : companion["length"].as<double>());
}

Result<Take> read_take_bytes(const val& bytes, const std::string& file_name, const val& companion) {
  const double file_bytes = byte_length(bytes, companion);
  if (file_bytes > kMaxFileBytes) return too_large("a file of " + megabytes(file_bytes), 4 * file_bytes);
  // The copies of the file live only while it is read: they are freed on return.
  const std::vector<std::uint8_t> data = bytes_from(bytes);
  const std::vector<std::uint8_t> extra =
      companion.isUndefined() ? std::vector<std::uint8_t>{} : bytes_from(companion);
  return read_take(data, file_name, extra);
}

// The user's mapping fix, {parts: {"left elbow": "label", ...}, scale}, from the options object (absent:
// none).
MappingOverride mapping_from_js(const val& options) {
  MappingOverride out;
  if (options.isUndefined() || options.isNull() || options.typeOf().as<std::string>() != "object") return out;
  const val mapping = options["mapping"];
  if (mapping.isUndefined() || mapping.isNull()) return out;
  const val parts = mapping["parts"];
  if (!parts.isUndefined() && !parts.isNull()) {
    const val keys = val::global("Object").call<val>("keys", parts);
    for (int i = 0; i < keys["length"].as<int>(); ++i) {
      const val label = parts[keys[i]];
      if (label.isString()) out.parts.emplace_back(keys[i].as<std::string>(), label.as<std::string>());
    }
  }
  if (mapping["scale"].isNumber()) out.scale = mapping["scale"].as<double>();
  return out;
}

// {parts: {body marker: the take's label}, confidence: {body marker: as the mapping shows a guess}}.
val guess_object(const GeometricLabels& guess, const Take& take) {
  val parts = val::object(), confidence = val::object();
  for (const auto& [marker, label] : geometric_label_parts(guess, take)) {
    parts.set(marker, label);
    confidence.set(marker, kGeometricGuessShown * guess.confidence[body_model().index_of(marker)]);
  }
  val out = val::object();
  out.set("parts", parts);
  out.set("confidence", confidence);
  return out;
}

val mapping_object(const BodyMapping& m) {
  val out = val::object();
  out.set("rig", m.rig);
  out.set("parts", string_array(m.parts));
  out.set("sources", string_array(m.sources));
  out.set("confidence", float64_from(m.confidence));
  out.set("missing", string_array(m.missing));
  out.set("analysesUnavailable", string_array(m.analyses_unavailable));
  out.set("heightM", m.height_m);
  out.set("scale", m.scale);
  out.set("scaleBasis", m.scale_basis);
  out.set("turnedUpright", m.turned_upright);
  return out;
}

// options: {companionName, mapping} (a string, the companion's name, is accepted too).
val read_take_js(const val& bytes, const val& file_name, const val& companion, const val& options) {
  if (!is_typed_array(bytes, "Uint8Array"))
    return invalid_argument("readTake(bytes, fileName): bytes must be a Uint8Array");
  if (!file_name.isString()) return invalid_argument("readTake(bytes, fileName): fileName must be a string");
  if (!companion.isUndefined() && !is_typed_array(companion, "Uint8Array"))
    return invalid_argument("readTake(..., companion): companion must be a Uint8Array");
  auto take = read_take_bytes(bytes, file_name.as<std::string>(), companion);
  if (!take) return error_object(take.error());
  take->mapping_override = mapping_from_js(options);
  if (const double needed = prepare_peak_bytes(*take, byte_length(bytes, companion));
      needed > kHeapBudgetBytes)
    return error_object(too_large("a take of " + std::to_string(take->frame_count()) + " frames × " +
                                      std::to_string(take->marker_count()) + " markers",
                                  needed));
  auto body = prepare_body_motion(std::move(*take));  // frees the take's positions once mapped
  if (!body) {
    // The file's labels travel with the refusal: unlabelled markers can then be assigned by hand.
    val refused = error_object(body.error());
    refused["error"].set("labels", string_array(take->labels));
    // Unlabelled markers: the guess by their places, too unsure to open the take by, starts the assignment.
    if (take->positions.rows() > 0)
      if (auto guess = label_markers_by_geometry(*take))
        refused["error"].set("guess", guess_object(*guess, *take));
    return refused;
  }
  // Only the take's facts are needed from here on: free its positions before the Float32 copy is made.
  take->positions.resize(0, 0);
  take->valid.resize(0, 0);

  val t = body_motion_object(*body);
  t.set("name", take->subject);
  t.set("format", take->format);
  t.set("fpsAssumed", take->fps_assumed);
  t.set("labels", string_array(take->labels));
  t.set("unit", take->source_unit);
  t.set("upAxis", std::string(1, take->source_up_axis));
  t.set("sourceMarkerCount", take->marker_count());
  t.set("mapping", mapping_object(body->mapping));
  val out = ok_object();
  out.set("take", t);
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_read_take) {
  emscripten::function("readTake", &keypose::bindings::read_take_js);
}
