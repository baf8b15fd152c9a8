// synthesizeTask(args) → task synthesis on a person × task corpus (issue 25; core/style/analyze_task_cell
// and leave_one_cell_out): the corpus's cells build the person × task model, completed over the cells that
// exist; one cell is analysed (a recorded one hidden and synthesised from the others, with its errors in mm;
// a missing one synthesised beside the other dancers' mean), or every cell in turn (leaveOneOut). This file
// only converts.
//
// args = {
//   cells: [{positions: Float32Array #frames·99 (metres, a prepared take or just the segment), fps,
//            startFrame?, endFrame? (both included; default the whole positions), person: string,
//            task: string}],          // at most one per (person, task)
//   person?, task?: string,           // the cell to analyse (both, unless leaveOneOut)
//   leaveOneOut?: boolean,
//   frames?, personRank?, ridge?      // time normalisation frames, R_p, the ALS ridge share
// }
// result (one cell) = {ok, person, task, recorded, hidden, frames, predictedFrames,
//   synthesis: Float32Array frames·99, taskMean: Float32Array frames·99, taskMeanPlusOffset: Float32Array,
//   recording: Float32Array | null, errorMm: {synthesis, taskMean, taskMeanPlusOffset} | null,
//   model: {people, tasks, observed: Uint8Array (#people·#tasks, cell j + #people·k), filledCells,
//           personRank, taskRank, iterations}, milliseconds}
// result (leaveOneOut) = {ok, cells: [{person, task, synthesisMm, taskMeanMm, taskMeanPlusOffsetMm, frames,
//   predictedFrames}], summary: {cells, synthesisMm, taskMeanMm, taskMeanPlusOffsetMm, synthesisBeatsBoth,
//   millisecondsPerCell}}
// Postures are in the body frame (travel and heading are not in the model). Or {ok: false, error} naming the
// cell or the option at fault.
#include <chrono>
#include <string>
#include <vector>

#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "core/style/analyze_task_cell.h"
#include "core/style/cut_task_cell.h"
#include "core/style/leave_one_cell_out.h"

namespace keypose::bindings {
namespace {

constexpr const char* kName = "synthesizeTask";

Result<std::vector<TaskCell>> cells_from_js(const val& cells, const StyleVectorOptions& vector) {
  if (!val::global("Array").call<bool>("isArray", cells) || cells["length"].as<int>() == 0)
    return make_error(ErrorCode::kInvalidArgument,
                      std::string(kName) + ": args.cells must be a non-empty array of cells");
  std::vector<TaskCell> out;
  for (int c = 0; c < cells["length"].as<int>(); ++c) {
    const val cell = cells[c];
    const std::string where = std::string(kName) + ": cells[" + std::to_string(c) + "]";
    if (cell.typeOf().as<std::string>() != "object" || cell.isNull())
      return make_error(ErrorCode::kInvalidArgument, where + " is not an object");
    std::string person, task;
    int start = 0, end = -1;
    OptionReader read(cell, where);
    read.text("person", person).text("task", task).integer("startFrame", start).integer("endFrame", end);
    if (!read.ok()) return read.error();
    auto positions = body_positions_from_js(cell["positions"], cell["fps"], where);
    if (!positions) return positions.error();
    if (end < 0) end = static_cast<int>(positions->rows()) - 1;
    auto made = cut_task_cell(*positions, start, end, person, task, vector);
    if (!made) return make_error(made.error().code, where + ": " + made.error().message);
    out.push_back(std::move(made).value());
  }
  return out;
}

val leave_one_out_object(const std::vector<LeaveOneOutCell>& cells) {
  val list = val::array();
  for (const LeaveOneOutCell& c : cells) {
    val o = val::object();
    o.set("person", c.person);
    o.set("task", c.task);
    o.set("synthesisMm", c.synthesis_mm);
    o.set("taskMeanMm", c.task_mean_mm);
    o.set("taskMeanPlusOffsetMm", c.task_mean_plus_offset_mm);
    o.set("frames", c.frames);
    o.set("predictedFrames", c.predicted_frames);
    list.call<void>("push", o);
  }
  const LeaveOneOutSummary s = summarize_leave_one_out(cells);
  val summary = val::object();
  summary.set("cells", s.cells);
  summary.set("synthesisMm", s.synthesis_mm);
  summary.set("taskMeanMm", s.task_mean_mm);
  summary.set("taskMeanPlusOffsetMm", s.task_mean_plus_offset_mm);
  summary.set("synthesisBeatsBoth", s.synthesis_beats_both);
  summary.set("millisecondsPerCell", s.milliseconds);
  val out = ok_object();
  out.set("cells", list);
  out.set("summary", summary);
  return out;
}

val analysis_object(const TaskCellAnalysis& a, const std::string& person, const std::string& task,
                    double ms) {
  const TaskModel& m = a.model;
  std::vector<std::uint8_t> observed(m.cell_frames.size());
  for (size_t i = 0; i < observed.size(); ++i) observed[i] = m.cell_frames[i] > 0;
  val model = val::object();
  model.set("people", string_array(m.people));
  model.set("tasks", string_array(m.tasks));
  model.set("observed", copy_to_js(observed));
  model.set("filledCells", m.completion.filled);
  model.set("personRank", static_cast<int>(m.completion.people.cols()) - 1);
  model.set("taskRank", static_cast<int>(m.completion.tasks.cols()) - 1);
  model.set("iterations", m.completion.iterations);
  val out = ok_object();
  out.set("person", person);
  out.set("task", task);
  out.set("recorded", a.recorded);
  out.set("hidden", a.hidden);
  out.set("frames", a.frames);
  out.set("predictedFrames", a.predicted_frames);
  out.set("synthesis", float32_from(a.synthesis));
  out.set("taskMean", float32_from(a.task_mean));
  out.set("taskMeanPlusOffset", float32_from(a.task_mean_plus_offset));
  out.set("recording", a.recording ? float32_from(*a.recording) : val::null());
  if (a.errors) {
    val e = val::object();
    e.set("synthesis", a.errors->synthesis_mm);
    e.set("taskMean", a.errors->task_mean_mm);
    e.set("taskMeanPlusOffset", a.errors->task_mean_plus_offset_mm);
    out.set("errorMm", e);
  } else {
    out.set("errorMm", val::null());
  }
  out.set("model", model);
  out.set("milliseconds", ms);
  return out;
}

val synthesize_task(const val& args) {
  if (args.typeOf().as<std::string>() != "object" || args.isNull())
    return invalid_argument(std::string(kName) + "(args): args must be an object");
  TaskSynthesisOptions options;
  std::string person, task;
  bool leave_one_out = false;
  OptionReader read(args, kName);
  read.text("person", person)
      .text("task", task)
      .boolean("leaveOneOut", leave_one_out)
      .integer("frames", options.vector.frames, Range::at_least(2))
      .integer("personRank", options.completion.person_rank, Range::at_least(0))
      .number("ridge", options.completion.ridge, Range::above(0));
  if (!read.ok()) return error_object(read.error());
  if (!leave_one_out && (person.empty() || task.empty()))
    return invalid_argument(std::string(kName) +
                            ": args.person and args.task name the cell (or leaveOneOut: true)");
  auto cells = cells_from_js(args["cells"], options.vector);
  if (!cells) return error_object(cells.error());
  if (leave_one_out) {
    auto measured = leave_one_cell_out(*cells, options);
    if (!measured)
      return error_object(
          make_error(measured.error().code, std::string(kName) + ": " + measured.error().message));
    return leave_one_out_object(*measured);
  }
  const auto start = std::chrono::steady_clock::now();
  auto analysis = analyze_task_cell(*cells, person, task, options);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!analysis)
    return error_object(
        make_error(analysis.error().code, std::string(kName) + ": " + analysis.error().message));
  return analysis_object(*analysis, person, task, ms);
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_synthesize_task) {
  emscripten::function("synthesizeTask", &keypose::bindings::synthesize_task);
}
