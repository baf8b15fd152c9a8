// recognizeStyle(args) → style analysis of dissertation chapter 4 for the app: every take cut into task
// segments at its keyposes, one cycle per person builds the position × people × task tensor (HOSVD), and
// every segment is recognised as a task and as a person (known components, 4.4.1) or, with alien, assigned
// to the categories whose trained range admits it or declared new (4.4.2).
//
// args = {
//   takes: [{positions: Float32Array #frames·99 (metres), fps, keyposeFrames: Int32Array ascending,
//            person?: string}],  // no person (or ''): a probe-only take (e.g. a dropped new take), no truth
//   period?: 0,          // segments per cycle; 0 finds each take's cycle (lowdim/find_cycle)
//   trainCycle?: 0,      // the cycle (0-based) whose segments build the tensor, the first of each cell
//   alien?: false,       // recognise alien components with trained values from validationCycle
//   validationCycle?: the first cycle after trainCycle (wrapping); its segments set F_k when alien
//   epsilon?: 0.05 or {task: 0.05, person: 0.05},  // threshold share f of eqs 4.4-4.5 per mode (the method:
//                        // 0.05 for new tasks and persons, 0.12 for task recognition in Table 4.3)
//   leaveOut?: {person?: string, task?: string},  // kept out of the tensor (and of F_k): probed as unseen
//   frames?: 24,         // frames per segment after resampling
//   ranks?: [0, 0, 0]    // HOSVD truncation ranks (position, people, task); 0 = full
// }
// Task labels are 'T1', 'T2', … (the segment's place in its take's cycle, from the take's first keypose);
// person labels are the takes' person strings.
//
// result = {ok,
//   segments: [{take, startFrame, endFrame, task: 'T…', person: string|null, cycle,
//               role: 'train' | 'validation' | 'probe'}],  // 'validation' only when alien
//   model: {people: [..], tasks: [..], ranks: Int32Array(3), framesPerSegment},
//   task, person: {              // one per recognition mode, labels = model.tasks / model.people
//     labels: [..],
//     trained: Float64Array | null,  // F_k per label (alien only)
//     results: [{segment, truth: string|null, predicted: string|null (null = new), newCategory,
//                scores: Float64Array (per label: weighted share of markers, eq. 4.3),
//                variation: Float64Array (per label: weighted mean distance V), accepted: [labels] (alien),
//                nearestNeighbour: string}],  // one per segment, in segment order
//     confusion: {labels: [...labels, 'new'?], counts: Int32Array (#labels², row truth, column predicted)}
//                // over the probes with a truth; 'new' is there when alien or something is left out: the
//                // row of truths the model has not seen, the column of probes declared new
//     probes, correct, accuracy (null without probes), nearestNeighbourAccuracy},
//   recognitionMs}               // mean time to recognise one segment in both modes
// or {ok: false, error: {code, message}} naming the take or the argument at fault.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "core/style/build_tensor_model.h"
#include "core/style/nearest_neighbour.h"
#include "core/style/recognize_alien.h"
#include "core/style/recognize_known.h"
#include "core/style/segment_tasks.h"
#include "core/style/style_vector.h"
#include "core/style/trained_variation.h"

namespace keypose::bindings {
namespace {

constexpr const char* kName = "recognizeStyle";
constexpr const char* kNewLabel = "new";

enum class Role { kTrain, kValidation, kProbe };

const char* role_name(Role r) {
  return r == Role::kTrain ? "train" : r == Role::kValidation ? "validation" : "probe";
}

struct Segment {
  int take = 0;
  TaskSegment range;
  std::string task;
  std::optional<std::string> person;
  Role role = Role::kProbe;
  Eigen::VectorXd vector;
};

struct Args {
  int period = 0;
  int train_cycle = 0;
  int validation_cycle = -1;  // -1: the first cycle after train_cycle
  bool alien = false;
  std::array<double, 3> epsilon{0, 0.05, 0.05};  // per StyleMode (people, task)
  std::string leave_out_person, leave_out_task;
  StyleVectorOptions vector;
  TensorModelOptions model;
};

bool is_object(const val& v) {
  return !v.isUndefined() && !v.isNull() && v.typeOf().as<std::string>() == "object";
}

bool is_integer(const val& v) {
  return v.isNumber() && std::isfinite(v.as<double>()) && std::floor(v.as<double>()) == v.as<double>();
}

// An optional whole-number member: absent keeps the fallback; anything else but an integer >= minimum is
// an error message.
std::string read_int(const val& args, const char* name, int minimum, int& out) {
  const val v = args[name];
  if (v.isUndefined() || v.isNull()) return "";
  if (!is_integer(v) || v.as<double>() < minimum)
    return std::string(kName) + ": args." + name + " must be an integer >= " + std::to_string(minimum);
  out = v.as<int>();
  return "";
}

std::string read_args(const val& args, Args& out) {
  const std::initializer_list<std::tuple<const char*, int, int*>> integers = {
      {"period", 0, &out.period},
      {"trainCycle", 0, &out.train_cycle},
      {"validationCycle", 0, &out.validation_cycle},
      {"frames", 2, &out.vector.frames}};
  for (auto [name, minimum, target] : integers)
    if (auto e = read_int(args, name, minimum, *target); !e.empty()) return e;
  const val alien = args["alien"];
  if (!alien.isUndefined() && !alien.isNull() && !alien.isTrue() && !alien.isFalse())
    return std::string(kName) + ": args.alien must be true or false";
  out.alien = alien.isTrue();
  // One share for both modes, or {task, person}: the method uses 0.05 to detect new tasks and persons and
  // 0.12 for task recognition of known and unknown people (Table 4.3).
  const val epsilon = args["epsilon"];
  auto share = [](const val& v, double& target) {
    if (v.isUndefined() || v.isNull()) return true;
    if (!v.isNumber() || !(v.as<double>() >= 0) || !(v.as<double>() < 1)) return false;
    target = v.as<double>();
    return true;
  };
  const bool by_mode = is_object(epsilon);
  if (!(by_mode ? share(epsilon["task"], out.epsilon[kTaskMode]) &&
                      share(epsilon["person"], out.epsilon[kPeopleMode])
                : share(epsilon, out.epsilon[kTaskMode]) && share(epsilon, out.epsilon[kPeopleMode])))
    return std::string(kName) + ": args.epsilon must be a number in [0, 1) or {task, person} of such numbers";
  const val leave = args["leaveOut"];
  if (!leave.isUndefined() && !leave.isNull()) {
    if (!is_object(leave)) return std::string(kName) + ": args.leaveOut must be {person?, task?}";
    const std::initializer_list<std::pair<const char*, std::string*>> labels = {
        {"person", &out.leave_out_person}, {"task", &out.leave_out_task}};
    for (auto [name, target] : labels) {
      const val v = leave[name];
      if (v.isUndefined() || v.isNull()) continue;
      if (!v.isString()) return std::string(kName) + ": args.leaveOut." + name + " must be a string";
      *target = v.as<std::string>();
    }
  }
  const val ranks = args["ranks"];
  if (!ranks.isUndefined() && !ranks.isNull()) {
    const bool array =
        val::global("Array").call<bool>("isArray", ranks) || is_typed_array(ranks, "Int32Array");
    if (!array || ranks["length"].as<int>() != 3)
      return std::string(kName) + ": args.ranks must be three integers (position, people, task; 0 = full)";
    for (int n = 0; n < 3; ++n) {
      if (!is_integer(ranks[n]) || ranks[n].as<double>() < 0)
        return std::string(kName) + ": args.ranks[" + std::to_string(n) + "] must be an integer >= 0";
      out.model.hosvd.ranks[n] = ranks[n].as<int>();
    }
  }
  return "";
}

// The keypose frames of one take: an Int32Array or an array of integers.
bool read_frames(const val& v, std::vector<int>& out) {
  if (is_typed_array(v, "Int32Array")) {
    out = emscripten::convertJSArrayToNumberVector<int>(v);
    return true;
  }
  if (!val::global("Array").call<bool>("isArray", v)) return false;
  out.clear();
  const int n = v["length"].as<int>();
  for (int i = 0; i < n; ++i) {
    if (!is_integer(v[i])) return false;
    out.push_back(v[i].as<int>());
  }
  return true;
}

// Every segment of one take, normalised and resampled; an error names the take.
Result<std::vector<Segment>> take_segments(const val& t, int index, const Args& args) {
  const std::string where = std::string(kName) + ": takes[" + std::to_string(index) + "]";
  if (!is_object(t)) return make_error(ErrorCode::kInvalidArgument, where + " is not an object");
  std::optional<std::string> person;
  const val p = t["person"];
  if (!p.isUndefined() && !p.isNull()) {
    if (!p.isString()) return make_error(ErrorCode::kInvalidArgument, where + ".person must be a string");
    if (!p.as<std::string>().empty()) person = p.as<std::string>();
  }
  const std::string named = person ? where + " ('" + *person + "')" : where;
  auto motion = body_motion_from_js(t["positions"], t["fps"], named);
  if (!motion) return motion.error();
  if (!motion->positions.allFinite())
    return make_error(ErrorCode::kInvalidArgument, named + ": positions contain non-finite values");
  std::vector<int> frames;
  if (!read_frames(t["keyposeFrames"], frames))
    return make_error(ErrorCode::kInvalidArgument, named + ": keyposeFrames must be an Int32Array of frames");
  SegmentTaskOptions options;
  options.period = args.period;
  auto ranges = segment_tasks(motion->positions, frames, options);
  if (!ranges) return make_error(ranges.error().code, named + ": " + ranges.error().message);
  std::vector<Segment> out;
  for (const TaskSegment& r : *ranges) {
    auto v = style_vector(motion->positions, r.start_frame, r.end_frame, args.vector);
    if (!v)
      return make_error(v.error().code, named + ": segment at frames " + std::to_string(r.start_frame) + "–" +
                                            std::to_string(r.end_frame) + ": " + v.error().message);
    out.push_back({index, r, "T" + std::to_string(r.task + 1), person, Role::kProbe, std::move(v).value()});
  }
  return out;
}

// The first cycle after train_cycle that some labelled take has, wrapping; -1 when there is none.
int first_other_cycle(const std::vector<Segment>& segments, int train_cycle) {
  int best = -1, wrapped = -1;
  for (const Segment& s : segments) {
    if (!s.person || s.range.cycle == train_cycle) continue;
    if (s.range.cycle > train_cycle && (best < 0 || s.range.cycle < best)) best = s.range.cycle;
    if (s.range.cycle < train_cycle && (wrapped < 0 || s.range.cycle < wrapped)) wrapped = s.range.cycle;
  }
  return best >= 0 ? best : wrapped;
}

val labels_of(const std::vector<int>& indices, const std::vector<std::string>& labels) {
  val out = val::array();
  for (int k : indices) out.call<void>("push", labels[k]);
  return out;
}

struct ModeOutcome {
  val js = val::object();
  double ms = 0;
};

Result<ModeOutcome> recognise_mode(const TensorModel& model, StyleMode mode,
                                   const std::vector<Segment>& segments, const Args& args) {
  const std::vector<std::string>& labels = model.labels(mode);
  AlienOptions alien_options;
  alien_options.threshold_share = args.epsilon[mode];
  std::vector<double> trained;
  if (args.alien) {
    std::vector<StyleSample> validation;
    for (const Segment& s : segments)
      if (s.role == Role::kValidation) validation.push_back({s.vector, *s.person, s.task});
    auto values = trained_variation(model, mode, validation, alien_options.recognition);
    if (!values)
      return make_error(values.error().code,
                        std::string(kName) + ": " + values.error().message +
                            " (alien recognition needs a second cycle of every category)");
    trained = std::move(values).value();
  }
  const bool with_new = args.alien || !args.leave_out_person.empty() || !args.leave_out_task.empty();
  const int size = static_cast<int>(labels.size()) + (with_new ? 1 : 0);
  std::vector<std::int32_t> counts(static_cast<size_t>(size) * size, 0);
  auto index_of = [&](const std::optional<std::string>& label) {
    const auto found = label ? std::find(labels.begin(), labels.end(), *label) : labels.end();
    return found == labels.end() ? static_cast<int>(labels.size()) : static_cast<int>(found - labels.begin());
  };
  int probes = 0, correct = 0, nn_correct = 0;
  ModeOutcome out;
  val results = val::array();
  for (size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    const auto start = std::chrono::steady_clock::now();
    auto known = recognize_known(model, mode, s.vector, alien_options.recognition);
    if (!known) return known.error();
    std::optional<AlienRecognition> verdict;
    if (args.alien) {
      auto a = recognize_alien(model, mode, s.vector, trained, alien_options);
      if (!a) return a.error();
      verdict = std::move(a).value();
    }
    out.ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    auto nn = nearest_neighbour(model, mode, s.vector);
    if (!nn) return nn.error();

    const int predicted = verdict ? verdict->predicted : known->predicted;
    const std::optional<std::string> truth =
        mode == kTaskMode ? (s.person ? std::optional<std::string>(s.task) : std::nullopt) : s.person;
    val r = val::object();
    r.set("segment", static_cast<int>(i));
    r.set("truth", truth ? val(*truth) : val::null());
    r.set("predicted", predicted >= 0 ? val(labels[predicted]) : val::null());
    r.set("newCategory", verdict ? verdict->new_category : false);
    r.set("scores", float64_from(known->scores));
    r.set("variation", float64_from(known->variation));
    if (verdict) r.set("accepted", labels_of(verdict->accepted, labels));
    r.set("nearestNeighbour", labels[nn->predicted]);
    results.call<void>("push", r);
    if (s.role != Role::kProbe || !truth) continue;
    const int row = index_of(truth);
    const int column = predicted >= 0 ? predicted : static_cast<int>(labels.size());
    if (row < size && column < size) ++counts[static_cast<size_t>(row) * size + column];
    ++probes;
    correct += row == column;
    nn_correct += labels[nn->predicted] == *truth;
  }
  std::vector<std::string> confusion_labels = labels;
  if (with_new) confusion_labels.push_back(kNewLabel);
  val confusion = val::object();
  confusion.set("labels", string_array(confusion_labels));
  confusion.set("counts", copy_to_js(counts));
  out.js.set("labels", string_array(labels));
  out.js.set("trained", args.alien ? float64_from(trained) : val::null());
  out.js.set("results", results);
  out.js.set("confusion", confusion);
  out.js.set("probes", probes);
  out.js.set("correct", correct);
  out.js.set("accuracy", probes ? val(static_cast<double>(correct) / probes) : val::null());
  out.js.set("nearestNeighbourAccuracy",
             probes ? val(static_cast<double>(nn_correct) / probes) : val::null());
  return out;
}

val recognize_style(const val& input) {
  if (!is_object(input)) return invalid_argument(std::string(kName) + "(args): args must be an object");
  Args args;
  if (auto e = read_args(input, args); !e.empty()) return invalid_argument(e);
  const val takes = input["takes"];
  if (!val::global("Array").call<bool>("isArray", takes) || takes["length"].as<int>() == 0)
    return invalid_argument(std::string(kName) + ": args.takes must be a non-empty array of takes");

  std::vector<Segment> segments;
  const int take_count = takes["length"].as<int>();
  for (int t = 0; t < take_count; ++t) {
    auto found = take_segments(takes[t], t, args);
    if (!found) return error_object(found.error());
    for (Segment& s : *found) segments.push_back(std::move(s));
  }

  // Roles: the first segment of each (person, task) cell in the training cycle builds the tensor; with
  // alien, the validation cycle's segments set the trained values; everything else is probed.
  const int validation_cycle =
      args.validation_cycle >= 0 ? args.validation_cycle : first_other_cycle(segments, args.train_cycle);
  std::vector<StyleSample> tensor_samples;
  std::map<std::pair<std::string, std::string>, bool> cells;
  for (Segment& s : segments) {
    if (!s.person) continue;
    const bool left_out = *s.person == args.leave_out_person || s.task == args.leave_out_task;
    if (left_out) continue;
    if (s.range.cycle == args.train_cycle) {
      bool& seen = cells[{*s.person, s.task}];
      if (!seen) {
        s.role = Role::kTrain;
        tensor_samples.push_back({s.vector, *s.person, s.task});
        seen = true;
      }
    } else if (args.alien && s.range.cycle == validation_cycle) {
      s.role = Role::kValidation;
    }
  }
  if (tensor_samples.empty())
    return error_object(make_error(ErrorCode::kNotEnoughData,
                                   std::string(kName) + ": no labelled take has a segment in cycle " +
                                       std::to_string(args.train_cycle + 1) + " to train on"));
  auto model = build_tensor_model(tensor_samples, args.model);
  if (!model)
    return error_object(make_error(model.error().code, std::string(kName) + ": the model of cycle " +
                                                           std::to_string(args.train_cycle + 1) + ": " +
                                                           model.error().message));

  auto task = recognise_mode(*model, kTaskMode, segments, args);
  if (!task) return error_object(task.error());
  auto person = recognise_mode(*model, kPeopleMode, segments, args);
  if (!person) return error_object(person.error());

  val segment_list = val::array();
  for (const Segment& s : segments) {
    val o = val::object();
    o.set("take", s.take);
    o.set("startFrame", s.range.start_frame);
    o.set("endFrame", s.range.end_frame);
    o.set("task", s.task);
    o.set("person", s.person ? val(*s.person) : val::null());
    o.set("cycle", s.range.cycle);
    o.set("role", std::string(role_name(s.role)));
    segment_list.call<void>("push", o);
  }
  val model_js = val::object();
  model_js.set("people", string_array(model->people));
  model_js.set("tasks", string_array(model->tasks));
  const std::vector<std::int32_t> ranks(model->hosvd.ranks.begin(), model->hosvd.ranks.end());
  model_js.set("ranks", copy_to_js(ranks));
  model_js.set("framesPerSegment", model->frames_per_segment);

  val out = ok_object();
  out.set("segments", segment_list);
  out.set("model", model_js);
  out.set("task", task->js);
  out.set("person", person->js);
  out.set("recognitionMs", segments.empty() ? 0.0 : (task->ms + person->ms) / segments.size());
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_recognize_style) {
  emscripten::function("recognizeStyle", &keypose::bindings::recognize_style);
}
