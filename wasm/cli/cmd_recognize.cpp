// keypose recognize --train SPEC.json --probe SPEC.json --mode task|person [--alien] [--epsilon SHARE]
//                   [--frames 24] [--ranks R1,R2,R3]
// Style analysis (dissertation chapter 4): the training segments build the position × people × task tensor
// (HOSVD), each probe segment is recognised as a known task or person (4.4.1) or, with --alien, assigned to
// the categories whose trained range admits it or declared new (4.4.2). A spec is {"segments": [{"file",
// "start_frame", "end_frame", "task", "person"}]}, file paths relative to the spec, labels strings or numbers
// (null allowed in a probe). In the training spec the first segment of each (person, task) goes into the
// tensor; further segments of the same cell come from other cycles and set the trained values for --alien.
// Prints {"mode", "alien", "model": {"people", "tasks", "ranks", "frames_per_segment"}, "results": [{"probe",
// "truth", "predicted", "new_category", "scores", "variation", "accepted", "nearest_neighbour"}], "accuracy",
// "nearest_neighbour_accuracy", "probes_with_truth", "recognition_ms"} (docs/cli.md). This file reads the
// specs and writes the JSON; the procedure is core/style/recognize_segments.
#include <array>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_io.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/read_style_spec.h"
#include "core/style/recognize_segments.h"

namespace keypose::cli {
namespace {

constexpr const char* kUsage =
    "recognize --train SPEC.json --probe SPEC.json --mode task|person [--alien] [--epsilon SHARE] "
    "[--frames 24] [--ranks R1,R2,R3]";

// Every segment of a spec as a style segment (numbered from `first` in StyleSegment::take).
Result<std::vector<StyleSegment>> read_spec(const std::string& spec_path,
                                            const StyleVectorOptions& vector_options, int first = 0) {
  auto spec = read_style_spec(spec_path);
  if (!spec) return spec.error();
  std::vector<StyleSegment> out;
  for (size_t s = 0; s < spec->segments.size(); ++s) {
    const SpecSegment& e = spec->segments[s];
    const std::string where = spec_path + ": segments[" + std::to_string(s) + "]";
    auto vector =
        style_vector(spec->motions.at(e.file).positions, e.start_frame, e.end_frame, vector_options);
    if (!vector)
      return make_error(vector.error().code, where + " (" + e.file + "): " + vector.error().message);
    StyleSegment segment;
    segment.take = first + static_cast<int>(s);
    segment.range.start_frame = e.start_frame;
    segment.range.end_frame = e.end_frame;
    segment.task = e.task.value_or("");
    segment.task_is_truth = e.task.has_value();
    segment.person = e.person;
    segment.vector = std::move(vector).value();
    out.push_back(std::move(segment));
  }
  return out;
}

bool parse_ranks(const std::string& text, std::array<int, 3>& ranks) {
  std::stringstream in(text);
  std::string part;
  for (int n = 0; n < 3; ++n) {
    if (!std::getline(in, part, ',')) return false;
    try {
      size_t used = 0;
      ranks[n] = std::stoi(part, &used);
      if (used != part.size() || ranks[n] < 0) return false;
    } catch (...) {
      return false;
    }
  }
  return !std::getline(in, part, ',');
}

nlohmann::json by_label(const std::vector<std::string>& labels, const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::object();
  for (size_t k = 0; k < labels.size(); ++k) out[labels[k]] = std::round(values[k] * 1e6) / 1e6;
  return out;
}

int run_recognize(const Args& input) {
  std::optional<std::string> train_path, probe_path, ranks_text;
  std::string mode_text = "task";
  bool alien = false;
  double epsilon = 0;
  StyleOptions options;
  std::vector<std::string> none;
  Options parser("recognize", kUsage);
  parser.text("--train", train_path, "the training spec (JSON)")
      .required()
      .text("--probe", probe_path, "the probe spec (JSON)")
      .required()
      .choice("--mode", mode_text, {"task", "person"}, "what to recognise")
      .required()
      .flag("--alien", alien, "also decide whether a probe is new (eqs 4.4-4.5)")
      .number("--epsilon", epsilon, "with --alien: the threshold share (default: the core's for the mode)",
              {0, 1})
      .integer("--frames", options.vector.frames, "frames per segment's style vector", {2})
      .text("--ranks", ranks_text, "R1,R2,R3: HOSVD truncation")
      .positionals(none, 0, 0);
  if (auto exit = parser.parse(input)) return *exit;
  const StyleMode mode = mode_text == "task" ? kTaskMode : kPeopleMode;
  options.alien = alien;
  options.recognize_tasks = mode == kTaskMode;
  options.recognize_people = mode == kPeopleMode;
  if (parser.given("--epsilon")) {
    if (!alien) return parser.fail("--epsilon goes with --alien");
    (mode == kTaskMode ? options.task_threshold_share : options.person_threshold_share) = epsilon;
  }
  if (ranks_text && !parse_ranks(*ranks_text, options.model.hosvd.ranks))
    return parser.fail("--ranks: '" + *ranks_text + "' is not R1,R2,R3");

  auto train = read_spec(*train_path, options.vector);
  if (!train) return print_error(train.error());
  auto probes = read_spec(*probe_path, options.vector, static_cast<int>(train->size()));
  if (!probes) return print_error(probes.error());

  // The training spec's first segment of each cell builds the tensor; the rest (other cycles) set the
  // trained values. The probe spec's segments are the probes.
  std::set<std::pair<std::string, std::string>> cells;
  for (size_t s = 0; s < train->size(); ++s) {
    StyleSegment& seg = (*train)[s];
    if (!seg.task_is_truth || !seg.person)
      return print_error(
          make_error(ErrorCode::kInvalidArgument,
                     *train_path + ": segments[" + std::to_string(s) + "] needs a task and a person label"));
    seg.role = cells.insert({*seg.person, seg.task}).second ? SegmentRole::kTrain : SegmentRole::kValidation;
  }
  std::vector<StyleSegment> segments = std::move(train).value();
  const size_t first_probe = segments.size();
  for (StyleSegment& p : *probes) segments.push_back(std::move(p));
  auto recognition = recognize_segments(std::move(segments), options);
  if (!recognition) return print_error(recognition.error());

  const ModeRecognition& m = mode == kTaskMode ? *recognition->task : *recognition->person;
  nlohmann::json results = nlohmann::json::array();
  for (size_t i = first_probe; i < m.segments.size(); ++i) {
    const SegmentRecognition& s = m.segments[i];
    nlohmann::json r = {
        {"probe", i - first_probe},
        {"truth", s.truth ? nlohmann::json(*s.truth) : nlohmann::json(nullptr)},
        {"predicted", s.predicted >= 0 ? nlohmann::json(m.labels[s.predicted]) : nlohmann::json(nullptr)},
        {"new_category", s.new_category},
        {"scores", by_label(m.labels, s.known.scores)},
        {"variation", by_label(m.labels, s.known.variation)},
        {"nearest_neighbour", m.labels[s.nearest_neighbour]}};
    if (s.alien) {
      nlohmann::json accepted = nlohmann::json::array();
      for (int k : s.alien->accepted) accepted.push_back(m.labels[k]);
      r["accepted"] = accepted;
      r["variation_ratio"] = by_label(m.labels, s.alien->ratio);
    }
    results.push_back(r);
  }
  const auto optional_number = [](std::optional<double> v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  const TensorModel& model = recognition->model;
  return print_json(
      {{"mode", mode_text},
       {"alien", alien},
       {"epsilon", alien ? nlohmann::json(m.threshold_share) : nlohmann::json(nullptr)},
       {"model",
        {{"people", model.people},
         {"tasks", model.tasks},
         {"ranks", model.hosvd.ranks},
         {"frames_per_segment", model.frames_per_segment},
         {"validation_segments", recognition->validation_segments},
         {"filled_cells", recognition->filled_cells},
         {"trained_variation", alien ? by_label(m.labels, m.trained) : nlohmann::json(nullptr)}}},
       {"results", results},
       {"probes_with_truth", m.probes},
       {"accuracy", optional_number(m.accuracy())},
       {"nearest_neighbour_accuracy", optional_number(m.nearest_neighbour_accuracy())},
       {"recognition_ms", recognition->recognition_ms}});
}

}  // namespace

const CommandRegistration kRegistration{"recognize", kUsage, run_recognize};

}  // namespace keypose::cli
