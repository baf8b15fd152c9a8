// recognizeStyle(args) → the style experiment of dissertation chapter 4 for the app (core/style/
// recognize_takes): every take cut into task segments at its keyposes, one cycle per person builds the
// position × people × task tensor (HOSVD), and every segment is recognised as a task and as a person (known
// components, 4.4.1) or, with alien, assigned to the categories whose trained range admits it or declared
// new (4.4.2). This file only converts: JS → StyleTake/StyleOptions, StyleRecognition → JS.
//
// args = {
//   takes: [{positions: Float32Array #frames·99 (metres), fps, keyposeFrames: Int32Array ascending,
//            person?: string}],  // no person (or ''): a probe-only take (e.g. a dropped new take), no truth
//   period?,          // segments per cycle; 0 finds each take's cycle (lowdim/find_cycle)
//   trainCycle?,      // the cycle (0-based) whose segments build the tensor, the first of each cell
//   alien?,           // recognise alien components with trained values from validationCycle
//   validationCycle?, // default: the first cycle after trainCycle (wrapping); its segments set F_k
//   epsilon?: number or {task?, person?},  // threshold share f of eqs 4.4-4.5, one for both modes or per
//   mode leaveOut?: {person?: string, task?: string},  // kept out of the tensor (and of F_k): probed as
//   unseen frames?,          // frames per segment after resampling ranks?: [position, people, task]  //
//   HOSVD truncation ranks; 0 = full
// }
// An absent option keeps the core's default (StyleOptions in core/style/style_recognition_types.h).
// Task labels are 'T1', 'T2', … (the segment's place in its take's cycle, from the take's first keypose);
// person labels are the takes' person strings.
//
// result = {ok,
//   segments: [{take, startFrame, endFrame, task: 'T…', person: string|null, cycle,
//               role: 'train' | 'validation' | 'probe'}],  // 'validation' only when alien
//   model: {people: [..], tasks: [..], ranks: Int32Array(3), framesPerSegment, filledCells},
//   epsilon: {task, person},     // the threshold shares used
//   task, person: {              // one per recognition mode, labels = model.tasks / model.people
//     labels: [..],
//     trained: Float64Array | null,  // F_k per label (alien only)
//     results: [{segment, truth: string|null, truthInModel, predicted: string|null (null = new),
//                newCategory, correct: boolean|null (null without truth),
//                scores: Float64Array (per label: weighted share of markers, eq. 4.3),
//                variation: Float64Array (per label: weighted mean distance V), accepted: [labels] (alien),
//                nearestNeighbour: string}],  // one per segment, in segment order
//     confusion: {labels: [...labels, 'new'?], counts: Int32Array (#labels², row truth, column predicted)}
//                // over the probes with a truth; 'new' is there when alien or a probe's truth is not in
//                // the model: the row of truths the model has not seen, the column of probes declared new
//     probes, correct, accuracy (null without probes), nearestNeighbourAccuracy},
//   recognitionMs}               // mean time to recognise one segment in both modes
// or {ok: false, error: {code, message}} naming the take or the argument at fault.
#include <cmath>
#include <string>
#include <vector>

#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "core/style/recognize_takes.h"

namespace keypose::bindings {
namespace {

constexpr const char* kName = "recognizeStyle";

bool present(const val& v) {
  return !v.isUndefined() && !v.isNull();
}

// The options of args (the one place that reads them, with the OptionReader: a wrong type is an error that
// names the option); an absent member keeps the core's default, the core checks the ranges.
Result<StyleOptions> style_options_from_js(const val& args) {
  StyleOptions o;
  OptionReader read(args, kName);
  read.integer("period", o.segmentation.period)
      .integer("trainCycle", o.train_cycle)
      .boolean("alien", o.alien)
      .integer("frames", o.vector.frames);
  if (present(args["validationCycle"])) {
    int cycle = 0;
    read.integer("validationCycle", cycle);
    o.validation_cycle = cycle;
  }
  // epsilon: one share for both modes, or {task?, person?}.
  const val epsilon = args["epsilon"];
  if (present(epsilon) && epsilon.typeOf().as<std::string>() == "object") {
    OptionReader per_mode(epsilon, std::string(kName) + ": epsilon");
    per_mode.number("task", o.task_threshold_share).number("person", o.person_threshold_share);
    if (!per_mode.ok()) return per_mode.error();
  } else if (present(epsilon)) {
    read.number("epsilon", o.task_threshold_share);
    o.person_threshold_share = o.task_threshold_share;
  }
  OptionReader leave_out(args["leaveOut"], std::string(kName) + ": leaveOut");
  leave_out.text("person", o.leave_out_person).text("task", o.leave_out_task);
  if (!read.ok()) return read.error();
  if (!leave_out.ok()) return leave_out.error();
  const val ranks = args["ranks"];
  if (present(ranks)) {
    const std::vector<int> r = emscripten::convertJSArrayToNumberVector<int>(ranks);
    if (r.size() != 3)
      return make_error(
          ErrorCode::kInvalidArgument,
          std::string(kName) + ": args.ranks must be three integers (position, people, task; 0 = full)");
    for (int n = 0; n < 3; ++n) o.model.hosvd.ranks[n] = r[n];
  }
  return o;
}

Result<std::vector<StyleTake>> takes_from_js(const val& takes) {
  if (!val::global("Array").call<bool>("isArray", takes) || takes["length"].as<int>() == 0)
    return make_error(ErrorCode::kInvalidArgument,
                      std::string(kName) + ": args.takes must be a non-empty array of takes");
  std::vector<StyleTake> out;
  for (int t = 0; t < takes["length"].as<int>(); ++t) {
    const val take = takes[t];
    const std::string where = std::string(kName) + ": takes[" + std::to_string(t) + "]";
    if (take.typeOf().as<std::string>() != "object" || take.isNull())
      return make_error(ErrorCode::kInvalidArgument, where + " is not an object");
    StyleTake s;
    if (present(take["person"]) && !take["person"].isString())
      return make_error(ErrorCode::kInvalidArgument, where + ".person must be a string");
    if (present(take["person"])) s.person = take["person"].as<std::string>();
    auto positions = body_positions_from_js(take["positions"], take["fps"], where);
    if (!positions) return positions.error();
    s.positions = std::move(*positions);
    const val frames = take["keyposeFrames"];
    if (!is_typed_array(frames, "Int32Array") && !val::global("Array").call<bool>("isArray", frames))
      return make_error(ErrorCode::kInvalidArgument,
                        where + ": keyposeFrames must be an Int32Array of frames");
    for (double f : emscripten::convertJSArrayToNumberVector<double>(frames)) {
      if (!std::isfinite(f) || f != std::floor(f))
        return make_error(ErrorCode::kInvalidArgument, where + ": keyposeFrames must be whole frame numbers");
      s.keypose_frames.push_back(static_cast<int>(f));
    }
    out.push_back(std::move(s));
  }
  return out;
}

val labels_of(const std::vector<int>& indices, const std::vector<std::string>& labels) {
  val out = val::array();
  for (int k : indices) out.call<void>("push", labels[k]);
  return out;
}

val optional_string(const std::optional<std::string>& s) {
  return s ? val(*s) : val::null();
}

val mode_object(const ModeRecognition& m) {
  val results = val::array();
  for (size_t i = 0; i < m.segments.size(); ++i) {
    const SegmentRecognition& s = m.segments[i];
    val r = val::object();
    r.set("segment", static_cast<int>(i));
    r.set("truth", optional_string(s.truth));
    r.set("truthInModel", s.truth ? val(s.truth_in_model) : val::null());
    r.set("predicted", s.predicted >= 0 ? val(m.labels[s.predicted]) : val::null());
    r.set("newCategory", s.new_category);
    r.set("correct", s.correct ? val(*s.correct) : val::null());
    r.set("scores", float64_from(s.known.scores));
    r.set("variation", float64_from(s.known.variation));
    if (s.alien) r.set("accepted", labels_of(s.alien->accepted, m.labels));
    r.set("nearestNeighbour", m.labels[s.nearest_neighbour]);
    results.call<void>("push", r);
  }
  val confusion = val::object();
  confusion.set("labels", string_array(m.confusion.labels));
  const std::vector<std::int32_t> counts(m.confusion.counts.begin(), m.confusion.counts.end());
  confusion.set("counts", copy_to_js(counts));
  const auto accuracy = m.accuracy(), nn_accuracy = m.nearest_neighbour_accuracy();
  val out = val::object();
  out.set("labels", string_array(m.labels));
  out.set("trained", m.trained.empty() ? val::null() : float64_from(m.trained));
  out.set("results", results);
  out.set("confusion", confusion);
  out.set("probes", m.probes);
  out.set("correct", m.correct);
  out.set("accuracy", accuracy ? val(*accuracy) : val::null());
  out.set("nearestNeighbourAccuracy", nn_accuracy ? val(*nn_accuracy) : val::null());
  return out;
}

val recognition_object(const StyleRecognition& r, const StyleOptions& options) {
  val segments = val::array();
  for (const StyleSegment& s : r.segments) {
    val o = val::object();
    o.set("take", s.take);
    o.set("startFrame", s.range.start_frame);
    o.set("endFrame", s.range.end_frame);
    o.set("task", s.task);
    o.set("person", optional_string(s.person));
    o.set("cycle", s.range.cycle);
    o.set("role", std::string(segment_role_name(s.role)));
    segments.call<void>("push", o);
  }
  val model = val::object();
  model.set("people", string_array(r.model.people));
  model.set("tasks", string_array(r.model.tasks));
  const std::vector<std::int32_t> ranks(r.model.hosvd.ranks.begin(), r.model.hosvd.ranks.end());
  model.set("ranks", copy_to_js(ranks));
  model.set("framesPerSegment", r.model.frames_per_segment);
  model.set("filledCells", r.filled_cells);  // cells no training segment gave, completed (complete_tensor)
  val epsilon = val::object();
  epsilon.set("task", options.task_threshold_share);
  epsilon.set("person", options.person_threshold_share);
  val out = ok_object();
  out.set("segments", segments);
  out.set("model", model);
  out.set("epsilon", epsilon);
  out.set("task", mode_object(*r.task));
  out.set("person", mode_object(*r.person));
  out.set("recognitionMs", r.recognition_ms);
  return out;
}

val recognize_style(const val& args) {
  if (args.typeOf().as<std::string>() != "object" || args.isNull())
    return invalid_argument(std::string(kName) + "(args): args must be an object");
  auto options = style_options_from_js(args);
  if (!options) return error_object(options.error());
  auto takes = takes_from_js(args["takes"]);
  if (!takes) return error_object(takes.error());
  auto recognition = recognize_takes(*takes, *options);
  if (!recognition)
    return error_object(
        make_error(recognition.error().code, std::string(kName) + ": " + recognition.error().message));
  return recognition_object(*recognition, *options);
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_recognize_style) {
  emscripten::function("recognizeStyle", &keypose::bindings::recognize_style);
}
