// keypose synthesize-task --train SPEC.json (--person P --task T --out FILE.trc|FILE.json | --leave-one-out)
//                         [--frames 24] [--person-rank 1] [--ridge 0.1]
// Task synthesis (issue 25): the spec's first segment of each (person, task) is a cell of the person × task
// model, which is completed over the cells that exist (core/style/complete_tensor); a cell, recorded or not,
// is rebuilt as motion at its own length and written as TRC (io/write_trc) or keypose-joints JSON (which
// `keypose convert` and the app read back). With --leave-one-out every cell that can be is hidden in turn and
// measured against the recording, next to the two baselines: prints {"cells": [{"person", "task",
// "synthesis_mm", "task_mean_mm", "task_mean_plus_offset_mm", "frames", "predicted_frames"}], "summary"}
// (docs/cli.md). The spec is the one `keypose recognize` reads (cli/read_style_spec); the procedures are
// core/style/build_task_model, synthesize_task and leave_one_cell_out.
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_io.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/read_style_spec.h"
#include "core/body/body_model.h"
#include "core/io/write_trc.h"
#include "core/style/build_task_model.h"
#include "core/style/cut_task_cell.h"
#include "core/style/leave_one_cell_out.h"
#include "core/style/synthesize_task.h"

namespace keypose::cli {
namespace {

constexpr const char* kUsage =
    "synthesize-task --train SPEC.json (--person P --task T --out FILE.trc|FILE.json | --leave-one-out) "
    "[--frames 24] [--person-rank 1] [--ridge 0.1]";

struct Corpus {
  std::vector<TaskCell> cells;
  std::vector<double> fps;  // per cell: its file's frame rate
  int repeats = 0;          // segments of a cell already taken (other cycles), not used
};

Result<Corpus> read_cells(const std::string& path, const StyleVectorOptions& vector) {
  auto spec = read_style_spec(path);
  if (!spec) return spec.error();
  Corpus out;
  std::set<std::pair<std::string, std::string>> seen;
  for (size_t s = 0; s < spec->segments.size(); ++s) {
    const SpecSegment& e = spec->segments[s];
    const std::string where = path + ": segments[" + std::to_string(s) + "]";
    if (!e.task || !e.person)
      return make_error(ErrorCode::kInvalidArgument, where + " needs a task and a person label");
    if (!seen.insert({*e.person, *e.task}).second) {
      ++out.repeats;
      continue;
    }
    const PreparedMotion& motion = spec->motions.at(e.file);
    auto cell = cut_task_cell(motion.positions, e.start_frame, e.end_frame, *e.person, *e.task, vector);
    if (!cell) return make_error(cell.error().code, where + " (" + e.file + "): " + cell.error().message);
    out.cells.push_back(std::move(cell).value());
    out.fps.push_back(motion.fps);
  }
  return out;
}

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// The keypose-joints layout of io/read_skeleton_json, with the cell's labels beside it.
std::string joints_json(const MatrixRX& posture, double fps, const std::string& person,
                        const std::string& task, bool recorded) {
  nlohmann::json names = nlohmann::json::array(), parents = nlohmann::json::array(),
                 frames = nlohmann::json::array();
  for (const BodyMarker& m : body_model().markers) {
    names.push_back(m.name);
    parents.push_back(m.parent);
  }
  for (Eigen::Index f = 0; f < posture.rows(); ++f) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < posture.cols(); ++c) row.push_back(std::round(posture(f, c) * 1e6) / 1e6);
    frames.push_back(std::move(row));
  }
  return nlohmann::json{
      {"format", "keypose-joints"}, {"fps", fps},      {"unit", "m"},          {"up", "z"},
      {"subject", person},          {"task", task},    {"recorded", recorded}, {"names", names},
      {"parents", parents},         {"frames", frames}}
      .dump(1);
}

nlohmann::json model_json(const TaskModel& model, const TaskSynthesisOptions& options) {
  const TensorCompletion& c = model.completion;
  return {{"people", model.people},
          {"tasks", model.tasks},
          {"frames_per_segment", model.frames_per_segment},
          {"filled_cells", c.filled},
          {"person_rank", c.people.cols() - 1},
          {"task_rank", c.tasks.cols() - 1},
          {"ridge", options.completion.ridge},
          {"iterations", c.iterations},
          {"observed_rms_mm", c.observed_rms * 1000}};
}

int run_leave_one_out(const Corpus& corpus, const TaskSynthesisOptions& options) {
  auto measured = leave_one_cell_out(corpus.cells, options);
  if (!measured) return print_error(measured.error());
  const auto mm = [](double v) { return std::round(v * 100) / 100; };
  nlohmann::json cells = nlohmann::json::array();
  for (const LeaveOneOutCell& c : *measured)
    cells.push_back({{"person", c.person},
                     {"task", c.task},
                     {"synthesis_mm", mm(c.synthesis_mm)},
                     {"task_mean_mm", mm(c.task_mean_mm)},
                     {"task_mean_plus_offset_mm", mm(c.task_mean_plus_offset_mm)},
                     {"frames", c.frames},
                     {"predicted_frames", c.predicted_frames}});
  const LeaveOneOutSummary s = summarize_leave_one_out(*measured);
  return print_json({{"cells", cells},
                     {"summary",
                      {{"cells", s.cells},
                       {"recorded_cells", corpus.cells.size()},
                       {"synthesis_mm", mm(s.synthesis_mm)},
                       {"task_mean_mm", mm(s.task_mean_mm)},
                       {"task_mean_plus_offset_mm", mm(s.task_mean_plus_offset_mm)},
                       {"synthesis_beats_both", s.synthesis_beats_both},
                       {"ms_per_cell", mm(s.milliseconds)}}}});
}

int run_synthesize_task(const Args& input) {
  std::optional<std::string> train_path, person, task, out_path;
  bool leave_one_out = false;
  TaskSynthesisOptions options;
  std::vector<std::string> none;
  Options parser("synthesize-task", kUsage);
  parser.text("--train", train_path, "the spec of the recorded cells (JSON, as for recognize)")
      .required()
      .text("--person", person, "the person to synthesise the task for")
      .text("--task", task, "the task to synthesise")
      .text("--out", out_path, "the synthesised segment: .trc or .json (keypose-joints)")
      .flag("--leave-one-out", leave_one_out, "hide each cell in turn and measure its synthesis in mm")
      .integer("--frames", options.vector.frames, "frames per segment's style vector", {2})
      .integer("--person-rank", options.completion.person_rank, "R_p: person factor columns", {0})
      .number("--ridge", options.completion.ridge, "the ALS ridge, a share of the cells' spread", {1e-9})
      .positionals(none, 0, 0);
  if (auto exit = parser.parse(input)) return *exit;
  const bool one = person || task || out_path;
  if (leave_one_out == one) return parser.fail("give either --person, --task and --out, or --leave-one-out");
  if (one && !(person && task && out_path)) return parser.fail("--person, --task and --out go together");
  std::string ext;
  if (one) {
    ext = lower_extension(*out_path);
    if (ext != "trc" && ext != "json")
      return parser.fail(*out_path + ": the output's extension says the format: .trc or .json");
  }
  auto corpus = read_cells(*train_path, options.vector);
  if (!corpus) return print_error(corpus.error());
  if (leave_one_out) return run_leave_one_out(*corpus, options);

  auto model = build_task_model(corpus->cells, options);
  if (!model) return print_error(model.error());
  auto segment = synthesize_task(*model, *person, *task);
  if (!segment) return print_error(segment.error());
  double fps = 0;  // the person's own recordings' rate
  for (size_t c = 0; c < corpus->cells.size() && fps == 0; ++c)
    if (corpus->cells[c].person == *person) fps = corpus->fps[c];
  std::string text;
  if (ext == "trc") {
    Take take;
    take.positions = segment->posture.cast<float>();
    take.valid = ValidityRX::Ones(segment->posture.rows(), kBodyMarkerCount);
    take.fps = fps;
    for (const BodyMarker& m : body_model().markers) take.labels.push_back(m.name);
    take.subject = *person;
    TrcWriteOptions o;
    const auto slash = out_path->find_last_of("/\\");
    o.file_name = slash == std::string::npos ? *out_path : out_path->substr(slash + 1);
    text = write_trc(take, o);
  } else {
    text = joints_json(segment->posture, fps, *person, *task, segment->recorded);
  }
  if (auto written = write_file_text(*out_path, text); !written) return print_error(written.error());
  return print_json({{"person", *person},
                     {"task", *task},
                     {"recorded", segment->recorded},
                     {"frames", segment->frames},
                     {"fps", fps},
                     {"out", *out_path},
                     {"repeats_ignored", corpus->repeats},
                     {"model", model_json(*model, options)}});
}

}  // namespace

const CommandRegistration kRegistration{"synthesize-task", kUsage, run_synthesize_task};

}  // namespace keypose::cli
