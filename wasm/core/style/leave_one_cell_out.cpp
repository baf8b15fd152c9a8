#include "core/style/leave_one_cell_out.h"

#include <chrono>
#include <string>

#include "core/style/analyze_task_cell.h"

namespace keypose {
namespace {

bool measurable(const std::vector<TaskCell>& cells, size_t hidden) {
  bool task_elsewhere = false, person_elsewhere = false;
  for (size_t c = 0; c < cells.size(); ++c) {
    if (c == hidden) continue;
    task_elsewhere |= cells[c].task == cells[hidden].task && cells[c].person != cells[hidden].person;
    person_elsewhere |= cells[c].person == cells[hidden].person && cells[c].task != cells[hidden].task;
  }
  return task_elsewhere && person_elsewhere;
}

}  // namespace

Result<std::vector<LeaveOneOutCell>> leave_one_cell_out(const std::vector<TaskCell>& cells,
                                                        const TaskSynthesisOptions& options) {
  std::vector<LeaveOneOutCell> out;
  for (size_t hidden = 0; hidden < cells.size(); ++hidden) {
    if (!measurable(cells, hidden)) continue;
    const TaskCell& real = cells[hidden];
    const auto start = std::chrono::steady_clock::now();
    auto analysis = analyze_task_cell(cells, real.person, real.task, options);
    if (!analysis)
      return make_error(analysis.error().code, "leave_one_cell_out: '" + real.person + "' / '" + real.task +
                                                   "': " + analysis.error().message);
    LeaveOneOutCell cell;
    cell.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    cell.person = real.person;
    cell.task = real.task;
    cell.frames = analysis->frames;
    cell.predicted_frames = analysis->predicted_frames;
    cell.synthesis_mm = analysis->errors->synthesis_mm;
    cell.task_mean_mm = analysis->errors->task_mean_mm;
    cell.task_mean_plus_offset_mm = analysis->errors->task_mean_plus_offset_mm;
    out.push_back(std::move(cell));
  }
  if (out.empty())
    return make_error(
        ErrorCode::kNotEnoughData,
        "leave_one_cell_out: no cell has both another dancer of its task and another task of its "
        "dancer");
  return out;
}

LeaveOneOutSummary summarize_leave_one_out(const std::vector<LeaveOneOutCell>& cells) {
  LeaveOneOutSummary s;
  for (const LeaveOneOutCell& c : cells) {
    ++s.cells;
    s.synthesis_mm += c.synthesis_mm;
    s.task_mean_mm += c.task_mean_mm;
    s.task_mean_plus_offset_mm += c.task_mean_plus_offset_mm;
    s.milliseconds += c.milliseconds;
    s.synthesis_beats_both += c.synthesis_mm < c.task_mean_mm && c.synthesis_mm < c.task_mean_plus_offset_mm;
  }
  if (s.cells) {
    s.synthesis_mm /= s.cells;
    s.task_mean_mm /= s.cells;
    s.task_mean_plus_offset_mm /= s.cells;
    s.milliseconds /= s.cells;
  }
  return s;
}

}  // namespace keypose
