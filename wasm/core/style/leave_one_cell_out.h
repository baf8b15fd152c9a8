// Task synthesis measured (issue 25): each recorded cell hidden in turn, the model built from the others
// synthesises it at the recording's length, and it and the two
// baselines (task_baselines) are compared with the hidden recording in millimetres.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/style/task_synthesis_types.h"

namespace keypose {

// cells: as build_task_model takes them; each measured cell is analyze_task_cell. A cell is measured when its
// task has another person's recording and its person another task (otherwise the model, and the baselines,
// know nothing of the task or the person); the rest are skipped. Every error is reconstruction_error's
// marker_mean_mm between the hidden posture and the candidate rebuilt at the hidden segment's frames
// (rebuild_style_segment), all three on the body model. Result: the measured cells in input order.
// kNotEnoughData when no cell can be measured; build_task_model's errors otherwise.
Result<std::vector<LeaveOneOutCell>> leave_one_cell_out(const std::vector<TaskCell>& cells,
                                                        const TaskSynthesisOptions& options = {});

// The mean of each error over the cells, and how many cells each baseline beats the synthesis on.
struct LeaveOneOutSummary {
  int cells = 0;
  double synthesis_mm = 0, task_mean_mm = 0, task_mean_plus_offset_mm = 0;
  int synthesis_beats_both = 0;  // cells where the synthesis is below both baselines
  double milliseconds = 0;       // mean per cell
};
LeaveOneOutSummary summarize_leave_one_out(const std::vector<LeaveOneOutCell>& cells);

}  // namespace keypose
