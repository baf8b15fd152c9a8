// The person × task model of a corpus that need not be complete (issue 25): every recorded cell's style
// vector (time-normalised to options.vector.frames), the tensor completed by alternating least squares over
// the cells that exist (complete_tensor, which states the model and its rank), and the lengths that give a
// synthesised segment its own timing back.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/style/task_synthesis_types.h"

namespace keypose {

// cells: at most one per (person, task), postures 3·33 wide with at least two frames. People and tasks are
// ordered by first appearance. task_frames[k] is the mean frame count of task k's recordings, tempo[j] the
// mean over person j's cells of frames / task_frames (so a missing cell is as much longer or shorter as the
// person is elsewhere). kEmptyInput without cells; kInvalidArgument for an empty label, a wrong width, fewer
// than two frames, non-finite values, frames < 2 or two cells of one (person, task) (the message names
// them); complete_tensor's errors otherwise.
Result<TaskModel> build_task_model(const std::vector<TaskCell>& cells,
                                   const TaskSynthesisOptions& options = {});

}  // namespace keypose
