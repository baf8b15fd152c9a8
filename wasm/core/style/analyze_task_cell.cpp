#include "core/style/analyze_task_cell.h"

#include "core/lowdim/reconstruction_error.h"
#include "core/style/build_task_model.h"
#include "core/style/rebuild_style_segment.h"
#include "core/style/synthesize_task.h"
#include "core/style/task_baselines.h"

namespace keypose {
namespace {

constexpr const char* kName = "analyze_task_cell: ";

Result<double> error_mm(const MatrixRX& real, const MatrixRX& candidate) {
  auto error = reconstruction_error(real, candidate);
  if (!error) return error.error();
  return error->marker_mean_mm;
}

}  // namespace

Result<TaskCellAnalysis> analyze_task_cell(const std::vector<TaskCell>& cells, const std::string& person,
                                           const std::string& task, const TaskSynthesisOptions& options) {
  int self = -1;
  bool has_person = false, has_task = false, task_elsewhere = false, person_elsewhere = false;
  for (size_t c = 0; c < cells.size(); ++c) {
    const bool p = cells[c].person == person, t = cells[c].task == task;
    has_person |= p;
    has_task |= t;
    task_elsewhere |= t && !p;
    person_elsewhere |= p && !t;
    if (p && t && self < 0) self = static_cast<int>(c);
  }
  if (!has_person)
    return make_error(ErrorCode::kInvalidArgument, kName + std::string("no cell of person '") + person + "'");
  if (!has_task)
    return make_error(ErrorCode::kInvalidArgument, kName + std::string("no cell of task '") + task + "'");
  TaskCellAnalysis out;
  out.recorded = self >= 0;
  out.hidden = out.recorded && task_elsewhere && person_elsewhere;
  if (!out.recorded && !task_elsewhere)
    return make_error(ErrorCode::kInvalidArgument,
                      kName + std::string("nobody but '") + person + "' recorded task '" + task + "'");
  std::vector<TaskCell> rest;
  if (out.hidden) {
    rest.reserve(cells.size() - 1);
    for (size_t c = 0; c < cells.size(); ++c)
      if (static_cast<int>(c) != self) rest.push_back(cells[c]);
  }
  auto model = build_task_model(out.hidden ? rest : cells, options);
  if (!model) return model.error();
  out.model = std::move(model).value();
  const int j = out.model.person_index(person), k = out.model.task_index(task);
  out.predicted_frames = out.hidden || !out.recorded ? out.model.frames_of(j, k) : 0;
  if (out.recorded) out.recording = cells[self].posture;
  out.frames = out.recorded ? static_cast<int>(cells[self].posture.rows()) : out.predicted_frames;
  auto synthesized = synthesize_task(out.model, person, task, out.frames);
  if (!synthesized) return synthesized.error();
  out.synthesis = std::move(synthesized->posture);
  if (task_elsewhere) {
    const TaskBaselines baselines = task_baselines(out.model, j, k);
    auto mean = rebuild_style_segment(baselines.task_mean, out.frames);
    auto offset = rebuild_style_segment(baselines.task_mean_plus_offset, out.frames);
    if (!mean) return mean.error();
    if (!offset) return offset.error();
    out.task_mean = std::move(mean).value();
    out.task_mean_plus_offset = std::move(offset).value();
  }
  if (out.hidden) {
    auto s = error_mm(*out.recording, out.synthesis);
    auto m = error_mm(*out.recording, out.task_mean);
    auto o = error_mm(*out.recording, out.task_mean_plus_offset);
    if (!s) return s.error();
    if (!m) return m.error();
    if (!o) return o.error();
    out.errors = TaskCellErrors{*s, *m, *o};
  }
  return out;
}

}  // namespace keypose
