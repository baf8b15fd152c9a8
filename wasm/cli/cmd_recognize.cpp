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
// "nearest_neighbour_accuracy", "probes_with_truth", "recognition_ms"} (docs/cli.md).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_io.h"
#include "cli/commands.h"
#include "cli/read_take_file.h"
#include "core/body/prepare_body_motion.h"
#include "core/style/build_tensor_model.h"
#include "core/style/nearest_neighbour.h"
#include "core/style/recognize_alien.h"
#include "core/style/recognize_known.h"
#include "core/style/style_vector.h"
#include "core/style/trained_variation.h"

namespace keypose::cli {
namespace {

constexpr const char* kUsage =
    "recognize --train SPEC.json --probe SPEC.json --mode task|person [--alien] [--epsilon SHARE] "
    "[--frames 24] [--ranks R1,R2,R3]";

struct SpecSegment {
  StyleSample sample;
  bool has_task = false, has_person = false;
};

// A label from the spec: a string as is, a number as its JSON text, null or absent as none.
Result<std::optional<std::string>> label_of(const nlohmann::json& entry, const char* key,
                                            const std::string& where) {
  if (!entry.contains(key) || entry[key].is_null()) return std::optional<std::string>();
  const nlohmann::json& v = entry[key];
  if (v.is_string()) {
    if (v.get<std::string>().empty())
      return make_error(ErrorCode::kInvalidArgument, where + ": \"" + key + "\" is an empty string");
    return std::optional<std::string>(v.get<std::string>());
  }
  if (v.is_number_integer()) return std::optional<std::string>(v.dump());
  return make_error(ErrorCode::kInvalidArgument,
                    where + ": \"" + key + "\" must be a string, an integer or null");
}

// Every segment of a spec as a style sample; each motion file is read and prepared once.
Result<std::vector<SpecSegment>> read_spec(const std::string& spec_path,
                                           const StyleVectorOptions& vector_options) {
  auto bytes = read_file_bytes(spec_path);
  if (!bytes) return bytes.error();
  const nlohmann::json doc = nlohmann::json::parse(bytes->begin(), bytes->end(), nullptr, false);
  if (doc.is_discarded()) return make_error(ErrorCode::kMalformedFile, spec_path + ": not valid JSON");
  if (!doc.is_object() || !doc.contains("segments") || !doc["segments"].is_array())
    return make_error(ErrorCode::kMalformedFile, spec_path + ": expected {\"segments\": [...]}");
  const std::filesystem::path base = std::filesystem::path(spec_path).parent_path();
  std::map<std::string, MatrixRX> motions;
  std::vector<SpecSegment> out;
  const nlohmann::json& segments = doc["segments"];
  for (size_t s = 0; s < segments.size(); ++s) {
    const nlohmann::json& e = segments[s];
    const std::string where = spec_path + ": segments[" + std::to_string(s) + "]";
    if (!e.is_object() || !e.contains("file") || !e["file"].is_string() || !e.contains("start_frame") ||
        !e["start_frame"].is_number_integer() || !e.contains("end_frame") ||
        !e["end_frame"].is_number_integer())
      return make_error(ErrorCode::kMalformedFile,
                        where + ": needs \"file\" (string), \"start_frame\" and \"end_frame\" (integers)");
    const std::filesystem::path file(e["file"].get<std::string>());
    const std::string path = (file.is_absolute() ? file : base / file).lexically_normal().string();
    auto found = motions.find(path);
    if (found == motions.end()) {
      auto take = read_take_file(path);
      if (!take) return take.error();
      auto motion = prepare_body_motion(*take);
      if (!motion) return make_error(motion.error().code, path + ": " + motion.error().message);
      found = motions.emplace(path, std::move(motion->positions)).first;
    }
    auto vector =
        style_vector(found->second, e["start_frame"].get<int>(), e["end_frame"].get<int>(), vector_options);
    if (!vector) return make_error(vector.error().code, where + " (" + path + "): " + vector.error().message);
    auto task = label_of(e, "task", where);
    if (!task) return task.error();
    auto person = label_of(e, "person", where);
    if (!person) return person.error();
    SpecSegment segment;
    segment.sample.vector = std::move(vector).value();
    segment.has_task = task->has_value();
    segment.has_person = person->has_value();
    segment.sample.task = task->value_or("");
    segment.sample.person = person->value_or("");
    out.push_back(std::move(segment));
  }
  if (out.empty()) return make_error(ErrorCode::kEmptyInput, spec_path + ": no segments");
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
  Args args = input;
  const auto train_path = take_option(args, "--train");
  const auto probe_path = take_option(args, "--probe");
  const auto mode_text = take_option(args, "--mode");
  const auto epsilon_text = take_option(args, "--epsilon");
  const auto frames_text = take_option(args, "--frames");
  const auto ranks_text = take_option(args, "--ranks");
  const bool alien = take_flag(args, "--alien");
  if (!args.empty() || !train_path || !probe_path || !mode_text) return usage_error(kUsage);
  if (*mode_text != "task" && *mode_text != "person") return usage_error(kUsage);
  const StyleMode mode = *mode_text == "task" ? kTaskMode : kPeopleMode;
  AlienOptions alien_options;
  StyleVectorOptions vector_options;
  TensorModelOptions model_options;
  try {
    size_t used = 0;
    if (epsilon_text) {
      alien_options.threshold_share = std::stod(*epsilon_text, &used);
      if (used != epsilon_text->size() || !alien) return usage_error(kUsage);
    }
    if (frames_text) {
      vector_options.frames = std::stoi(*frames_text, &used);
      if (used != frames_text->size() || vector_options.frames < 2) return usage_error(kUsage);
    }
  } catch (...) {
    return usage_error(kUsage);
  }
  if (ranks_text && !parse_ranks(*ranks_text, model_options.hosvd.ranks)) return usage_error(kUsage);

  auto train = read_spec(*train_path, vector_options);
  if (!train) return print_error(train.error());
  auto probes = read_spec(*probe_path, vector_options);
  if (!probes) return print_error(probes.error());

  // The first segment of each cell builds the tensor; the rest (other cycles) set the trained values.
  std::vector<StyleSample> tensor_samples, validation;
  std::map<std::pair<std::string, std::string>, bool> cells;
  for (size_t s = 0; s < train->size(); ++s) {
    const SpecSegment& seg = (*train)[s];
    if (!seg.has_task || !seg.has_person)
      return print_error(
          make_error(ErrorCode::kInvalidArgument,
                     *train_path + ": segments[" + std::to_string(s) + "] needs a task and a person label"));
    auto& seen = cells[{seg.sample.person, seg.sample.task}];
    (seen ? validation : tensor_samples).push_back(seg.sample);
    seen = true;
  }
  auto model = build_tensor_model(tensor_samples, model_options);
  if (!model) return print_error(model.error());
  std::vector<double> trained;
  if (alien) {
    auto values = trained_variation(*model, mode, validation, alien_options.recognition);
    if (!values)
      return print_error(make_error(
          values.error().code, values.error().message + " (give each category a second cycle in --train)"));
    trained = std::move(values).value();
  }

  const std::vector<std::string>& labels = model->labels(mode);
  auto is_category = [&](const std::string& label) {
    return std::find(labels.begin(), labels.end(), label) != labels.end();
  };
  nlohmann::json results = nlohmann::json::array();
  int with_truth = 0, correct = 0, nn_correct = 0;
  double total_ms = 0;
  for (size_t p = 0; p < probes->size(); ++p) {
    const SpecSegment& probe = (*probes)[p];
    const bool has_truth = mode == kTaskMode ? probe.has_task : probe.has_person;
    const std::string truth = mode == kTaskMode ? probe.sample.task : probe.sample.person;
    const auto start = std::chrono::steady_clock::now();
    auto known = recognize_known(*model, mode, probe.sample.vector, alien_options.recognition);
    if (!known) return print_error(known.error());
    std::optional<AlienRecognition> verdict;
    if (alien) {
      auto a = recognize_alien(*model, mode, probe.sample.vector, trained, alien_options);
      if (!a) return print_error(a.error());
      verdict = std::move(a).value();
    }
    total_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    auto nn = nearest_neighbour(*model, mode, probe.sample.vector);
    if (!nn) return print_error(nn.error());

    const int predicted = verdict ? verdict->predicted : known->predicted;
    nlohmann::json r = {
        {"probe", p},
        {"truth", has_truth ? nlohmann::json(truth) : nlohmann::json(nullptr)},
        {"predicted", predicted >= 0 ? nlohmann::json(labels[predicted]) : nlohmann::json(nullptr)},
        {"new_category", verdict ? verdict->new_category : false},
        {"scores", by_label(labels, known->scores)},
        {"variation", by_label(labels, known->variation)},
        {"nearest_neighbour", labels[nn->predicted]}};
    if (verdict) {
      nlohmann::json accepted = nlohmann::json::array();
      for (int k : verdict->accepted) accepted.push_back(labels[k]);
      r["accepted"] = accepted;
      r["variation_ratio"] = by_label(labels, verdict->ratio);
    }
    results.push_back(r);
    if (has_truth) {
      ++with_truth;
      const bool known_label = is_category(truth);
      if (verdict)
        correct += known_label ? (predicted >= 0 && labels[predicted] == truth) : verdict->new_category;
      else
        correct += predicted >= 0 && labels[predicted] == truth;
      nn_correct += labels[nn->predicted] == truth;
    }
  }
  nlohmann::json trained_json = alien ? by_label(labels, trained) : nlohmann::json(nullptr);
  return print_json(
      {{"mode", *mode_text},
       {"alien", alien},
       {"epsilon", alien ? nlohmann::json(alien_options.threshold_share) : nlohmann::json(nullptr)},
       {"model",
        {{"people", model->people},
         {"tasks", model->tasks},
         {"ranks", model->hosvd.ranks},
         {"frames_per_segment", model->frames_per_segment},
         {"validation_segments", validation.size()},
         {"trained_variation", trained_json}}},
       {"results", results},
       {"probes_with_truth", with_truth},
       {"accuracy",
        with_truth ? nlohmann::json(static_cast<double>(correct) / with_truth) : nlohmann::json(nullptr)},
       {"nearest_neighbour_accuracy",
        with_truth ? nlohmann::json(static_cast<double>(nn_correct) / with_truth) : nlohmann::json(nullptr)},
       {"recognition_ms", probes->empty() ? 0.0 : total_ms / probes->size()}});
}

}  // namespace

const CommandRegistration kRegistration{"recognize", kUsage, run_recognize};

}  // namespace keypose::cli
