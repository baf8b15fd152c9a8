// The analysis of one person × task cell (issue 25), as the Style view, the binding and the leave-one-out
// measurement run it: a recorded cell is hidden and synthesised from the other cells, then compared with its
// recording and with the two baselines; a cell nobody recorded is synthesised from all of them, beside the
// other dancers' mean of its task.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "core/style/task_synthesis_types.h"

namespace keypose {

struct TaskCellErrors {  // mean marker distance to the recording, mm (reconstruction_error's marker_mean_mm)
  double synthesis_mm = 0, task_mean_mm = 0, task_mean_plus_offset_mm = 0;
};

struct TaskCellAnalysis {
  TaskModel model;           // built without the cell when it was hidden
  bool recorded = false;     // the corpus has the cell
  bool hidden = false;       // recorded, and synthesised from the other cells (the errors are measured)
  int frames = 0;            // the recording's, else the model's prediction (TaskModel::frames_of)
  int predicted_frames = 0;  // the model's length for the cell when it is missing
  MatrixRX synthesis;        // frames by 3·33 (synthesize_task)
  MatrixRX task_mean;        // the other dancers' time-aligned mean, rebuilt at the same frames
  MatrixRX task_mean_plus_offset;
  std::optional<MatrixRX> recording;     // the recorded posture when the cell exists
  std::optional<TaskCellErrors> errors;  // when hidden
};

// cells: as build_task_model takes them. A recorded cell is hidden when another person has its task and its
// person another task (else it is synthesised with itself in the model, and no error is measured).
// kInvalidArgument for a person or a task that no cell has, or a missing cell whose task nobody else
// recorded; build_task_model's errors otherwise.
Result<TaskCellAnalysis> analyze_task_cell(const std::vector<TaskCell>& cells, const std::string& person,
                                           const std::string& task, const TaskSynthesisOptions& options = {});

}  // namespace keypose
