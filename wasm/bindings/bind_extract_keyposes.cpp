// extractKeyposes(positions, fps, beatTimes, options) → {ok, method, energy: {global, local}, candidates:
// {global, local}, keyposes: [{frame, time, beat, source}], optimalRmsMm}. Energies are in threshold units
// (energy / the take's energy unit), so the curve and the thresholds the user moves share one scale.
// options.method 'energy' (default) | 'optimal'; for 'optimal', count (K, 0: by budgetMm, both 0: as many
// as the energy method finds) and budgetMm (RMS rebuild error, mm).
#include <cmath>

#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "bindings/option_declarations.h"
#include "core/body/body_model.h"
#include "core/keypose/extract_keyposes.h"

namespace keypose::bindings {
namespace {

val scaled_curve(const std::vector<double>& curve, double unit) {
  std::vector<double> out(curve.size());
  for (std::size_t i = 0; i < curve.size(); ++i) out[i] = curve[i] / unit;
  return float32_from(out);
}

val candidate_frames(const std::vector<Candidate>& candidates) {
  std::vector<std::int32_t> frames;
  for (const auto& c : candidates) frames.push_back(c.frame);
  return copy_to_js(frames);
}

val extract_keyposes_js(const val& positions, const val& fps, const val& beat_times, const val& options) {
  auto motion = body_motion_from_js(positions, fps, "extractKeyposes(positions, fps, ...)");
  if (!motion) return error_object(motion.error());
  if (!is_typed_array(beat_times, "Float64Array"))
    return invalid_argument("extractKeyposes(..., beatTimes): beatTimes must be a Float64Array of seconds");
  BeatGrid beats;
  beats.times_s = doubles_from(beat_times);
  beats.confidence.assign(beats.times_s.size(), 1.0);

  KeyposeOptions o;
  OptionReader read(options, "extractKeyposes");
  declare_keypose_options(read, o);
  if (!read.ok()) return error_object(read.error());

  auto result = extract_keyposes(*motion, beats, o);
  if (!result) return error_object(result.error());

  val energy = val::object();
  energy.set("global", scaled_curve(result->energy.global, result->global_unit));
  energy.set("local", scaled_curve(result->energy.local, result->local_unit));
  energy.set("fps", result->energy.fps);
  val candidates = val::object();
  candidates.set("global", candidate_frames(result->global_candidates));
  candidates.set("local", candidate_frames(result->local_candidates));
  val keyposes = val::array();
  for (const Keypose& k : result->keyposes) {
    val item = val::object();
    item.set("frame", k.frame);
    item.set("time", k.time_s);
    item.set("beat", k.beat);
    item.set("source", std::string(keypose_source_name(k.source)));
    keyposes.call<void>("push", item);
  }
  val out = ok_object();
  out.set("method", std::string(keypose_method_name(result->method)));
  out.set("optimalRmsMm", result->optimal_rms_mm);
  out.set("energy", energy);
  out.set("candidates", candidates);
  out.set("keyposes", keyposes);
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_extract_keyposes) {
  emscripten::function("extractKeyposes", &keypose::bindings::extract_keyposes_js);
}
