// Task synthesis (issue 25; Vasilescu 2002, "Human motion signatures"): a task as a given person dances it,
// recorded or not, read off the completed person × task model and rebuilt as motion at its own length.
#pragma once

#include <string>

#include "core/result.h"
#include "core/style/task_synthesis_types.h"

namespace keypose {

struct SynthesizedSegment {
  MatrixRX posture;       // frames by 3·33, metres, in the body frame (rebuild_style_segment)
  bool recorded = false;  // the cell exists in the corpus (the model's value, not the recording, is returned)
  int frames = 0;         // model.frames_of(person, task) unless a length was asked for
};

// The model's cell G (t̃_task ⊗ p̃_person) rebuilt at `frames` (0: model.frames_of, the recorded length or,
// for a missing cell, the task's mean length scaled by the person's tempo ratio). kInvalidArgument for a
// person or task the model does not have (named), or frames of 1 or less than 0.
Result<SynthesizedSegment> synthesize_task(const TaskModel& model, const std::string& person,
                                           const std::string& task, int frames = 0);

}  // namespace keypose
