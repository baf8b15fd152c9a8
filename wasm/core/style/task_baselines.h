// The two baselines that task synthesis is measured against (issue 25): what a cell would be without the
// multilinear model.
#pragma once

#include <Eigen/Core>

#include "core/style/task_synthesis_types.h"

namespace keypose {

struct TaskBaselines {
  Eigen::VectorXd task_mean;              // the mean of the task's recorded cells of the other people
  Eigen::VectorXd task_mean_plus_offset;  // that plus the person's mean offset from the task means
};

// In the time-normalised style vectors (so "time-aligned": frame l of every segment at the same share of its
// duration). The task mean is over the people other than `person` who have the task; the offset is the mean,
// over the person's other recorded tasks, of their cell minus that task's mean over every person who has it
// (zero when the person has no other task). Asserts indices in range and another person with the task.
TaskBaselines task_baselines(const TaskModel& model, int person, int task);

}  // namespace keypose
