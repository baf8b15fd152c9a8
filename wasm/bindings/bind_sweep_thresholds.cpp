// sweepThresholds(positions, fps, beatTimes, referenceTimes, options) → {ok, rows: [{prime, height,
// global: {precision, recall, fMeasure, extracted, matched, reference}, combined: {...}}]}: precision and
// recall as Th_Pr^G and Diff_Ht^G vary (the method's figures 2.27–2.30), for a take with known keyposes.
// options: the keypose options (declare_keypose_options) plus {primes, heights, heightsAtBasePrime: arrays,
// toleranceS}.
#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "bindings/option_declarations.h"
#include "core/keypose/compute_energy.h"
#include "core/keypose/keypose_accuracy.h"

namespace keypose::bindings {
namespace {

val scores_object(const AccuracyScores& s) {
  val out = val::object();
  out.set("precision", s.precision);
  out.set("recall", s.recall);
  out.set("fMeasure", s.f_measure);
  out.set("extracted", s.extracted_count);
  out.set("matched", s.matched);
  out.set("reference", s.reference_count);
  return out;
}

val sweep_thresholds_js(const val& positions, const val& fps, const val& beat_times,
                        const val& reference_times, const val& options) {
  auto motion = body_motion_from_js(positions, fps, "sweepThresholds(positions, fps, ...)");
  if (!motion) return error_object(motion.error());
  if (!is_typed_array(beat_times, "Float64Array") || !is_typed_array(reference_times, "Float64Array"))
    return invalid_argument("sweepThresholds: beatTimes and referenceTimes must be Float64Arrays of seconds");
  KeyposeOptions base;
  SweepOptions sweep;
  OptionReader read(options, "sweepThresholds");
  declare_keypose_options(read, base);
  declare_sweep_options(read, sweep);
  if (!read.ok()) return error_object(read.error());

  auto energy = compute_energy(*motion, base.energy);
  if (!energy) return error_object(energy.error());
  auto rows = sweep_thresholds(*energy, doubles_from(beat_times), doubles_from(reference_times), base, sweep);
  if (!rows) return error_object(rows.error());
  val list = val::array();
  for (const SweepRow& r : *rows) {
    val row = val::object();
    row.set("prime", r.prime_threshold);
    row.set("height", r.height_threshold);
    row.set("global", scores_object(r.global_only));
    row.set("combined", scores_object(r.combined));
    list.call<void>("push", row);
  }
  val out = ok_object();
  out.set("rows", list);
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_sweep_thresholds) {
  emscripten::function("sweepThresholds", &keypose::bindings::sweep_thresholds_js);
}
