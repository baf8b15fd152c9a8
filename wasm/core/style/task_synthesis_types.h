// The data of task synthesis and style translation (issue 25, the method's "task translation"): recorded
// person × task segments at their own length, the completed person × task model built from them, a segment
// it synthesises, and the leave-one-cell-out measurement.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/style/complete_tensor.h"
#include "core/style/style_vector.h"
#include "core/types.h"

namespace keypose {

// One recorded segment of a person dancing a task: its posture normalised as the style vector normalises it
// (each frame in its own body frame by default: travel and heading removed), at its own frames.
struct TaskCell {
  std::string person, task;
  MatrixRX posture;  // #frames (at least 2) by 3·33, metres
};

struct TaskSynthesisOptions {
  StyleVectorOptions vector;  // frames of the time normalisation, and the normalisation itself
  TensorCompletionOptions completion;
};

// The person × task model of a corpus: the style vectors of its cells, completed (complete_tensor), with
// the lengths that give a synthesised segment its own timing back.
struct TaskModel {
  int frames_per_segment = 0;
  std::vector<std::string> people, tasks;  // in order of first appearance
  std::vector<int> cell_frames;            // j + #people·k: the recorded segment's frames, 0 where missing
  std::vector<double> task_frames;         // per task: the mean frames of the people who have it
  // Per person: the mean over their cells of frames / task_frames (above 1: slower than the others).
  std::vector<double> tempo;
  TensorCompletion completion;  // completion.completed holds the observed style vectors as given

  int people_count() const { return static_cast<int>(people.size()); }
  bool observed(int person, int task) const {
    return cell_frames[person + static_cast<size_t>(people.size()) * task] > 0;
  }
  // The frames of cell (j, k): the recorded ones where it exists; for a missing cell the task's mean length
  // across the people who have it scaled by the person's tempo ratio, rounded, at least 2.
  int frames_of(int person, int task) const {
    if (observed(person, task)) return cell_frames[person + static_cast<size_t>(people.size()) * task];
    return std::max(2, static_cast<int>(std::lround(task_frames[task] * tempo[person])));
  }
  int person_index(const std::string& name) const { return index_in(people, name); }
  int task_index(const std::string& name) const { return index_in(tasks, name); }

 private:
  static int index_in(const std::vector<std::string>& labels, const std::string& name) {
    const auto it = std::find(labels.begin(), labels.end(), name);
    return it == labels.end() ? -1 : static_cast<int>(it - labels.begin());
  }
};

// One cell hidden, synthesised from the rest, and measured against the hidden recording: the mean marker
// distance (mm, every marker and frame, reconstruction_error's marker_mean_mm) at the recording's frames.
struct LeaveOneOutCell {
  std::string person, task;
  int frames = 0;                       // the hidden segment's
  int predicted_frames = 0;             // the length the model gives the cell when it is missing (frames_of)
  double synthesis_mm = 0;              // the model's cell
  double task_mean_mm = 0;              // the other dancers' time-aligned mean of the task
  double task_mean_plus_offset_mm = 0;  // that mean plus the person's mean offset from the task means
  double milliseconds = 0;              // to build the model without the cell and synthesise it
};

}  // namespace keypose
