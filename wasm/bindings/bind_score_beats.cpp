// scoreBeats(referenceTimes, estimatedTimes) → {ok, fMeasure, precision, recall, cmlc, cmlt, amlc, amlt,
//   referenceCount, estimatedCount} (mir_eval's definitions, beats before 5 s ignored);
// scoreTempo(estimatedBpm, referenceBpm) → {ok, acc1, acc2} (within 4 %; acc2 also allows ×2, ×3, ½, ⅓).
// So that a browser benchmark scores every tracker, ours and its peers, with the same code as the unit tests.
#include <cmath>
#include <string>
#include <vector>

#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "core/rhythm/beat_scores.h"

namespace keypose::bindings {
namespace {

// Beat times as doubles, or an error message naming the argument and the first bad entry.
std::string read_times(const val& array, const char* name, std::vector<double>& out) {
  if (!is_typed_array(array, "Float64Array") && !is_typed_array(array, "Float32Array"))
    return std::string("scoreBeats(referenceTimes, estimatedTimes): ") + name +
           " must be a Float64Array of beat times in seconds";
  out = doubles_from(array);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!std::isfinite(out[i]))
      return std::string("scoreBeats: ") + name + "[" + std::to_string(i) + "] is not a finite number";
    if (i > 0 && out[i] < out[i - 1])
      return std::string("scoreBeats: ") + name + " must be increasing, but [" + std::to_string(i) +
             "] = " + std::to_string(out[i]) + " comes after " + std::to_string(out[i - 1]);
  }
  return {};
}

val score_beats_js(const val& reference_times, const val& estimated_times) {
  std::vector<double> reference, estimated;
  if (auto message = read_times(reference_times, "referenceTimes", reference); !message.empty())
    return invalid_argument(message);
  if (auto message = read_times(estimated_times, "estimatedTimes", estimated); !message.empty())
    return invalid_argument(message);
  const BeatScores s = beat_scores(reference, estimated);
  val out = ok_object();
  out.set("fMeasure", s.f_measure);
  out.set("precision", s.precision);
  out.set("recall", s.recall);
  out.set("cmlc", s.cmlc);
  out.set("cmlt", s.cmlt);
  out.set("amlc", s.amlc);
  out.set("amlt", s.amlt);
  out.set("referenceCount", s.reference_count);
  out.set("estimatedCount", s.estimated_count);
  return out;
}

val score_tempo_js(const val& estimated_bpm, const val& reference_bpm) {
  if (!estimated_bpm.isNumber() || !reference_bpm.isNumber() || !std::isfinite(estimated_bpm.as<double>()) ||
      !(reference_bpm.as<double>() > 0) || !std::isfinite(reference_bpm.as<double>()))
    return invalid_argument(
        "scoreTempo(estimatedBpm, referenceBpm): both must be finite numbers, referenceBpm positive");
  const TempoScores t = tempo_scores(estimated_bpm.as<double>(), reference_bpm.as<double>());
  val out = ok_object();
  out.set("acc1", t.acc1);
  out.set("acc2", t.acc2);
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_score_beats) {
  emscripten::function("scoreBeats", &keypose::bindings::score_beats_js);
  emscripten::function("scoreTempo", &keypose::bindings::score_tempo_js);
}
