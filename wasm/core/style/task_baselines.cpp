#include "core/style/task_baselines.h"

#include <cassert>

namespace keypose {
namespace {

Eigen::VectorXd cell_of(const Tensor3& t, int person, int task) {
  return Eigen::Map<const Eigen::VectorXd>(
      t.values.data() + static_cast<size_t>(t.dims[0]) * (person + static_cast<size_t>(t.dims[1]) * task),
      t.dims[0]);
}

// The mean of task k's recorded cells, leaving out person `except` (-1: none).
Eigen::VectorXd mean_of_task(const TaskModel& model, int task, int except, int& count) {
  const Tensor3& t = model.completion.completed;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(t.dims[0]);
  count = 0;
  for (int j = 0; j < model.people_count(); ++j)
    if (j != except && model.observed(j, task)) {
      sum += cell_of(t, j, task);
      ++count;
    }
  return count ? Eigen::VectorXd(sum / count) : sum;
}

}  // namespace

TaskBaselines task_baselines(const TaskModel& model, int person, int task) {
  assert(person >= 0 && person < model.people_count() && task >= 0 &&
         task < static_cast<int>(model.tasks.size()));
  int count = 0;
  TaskBaselines out;
  out.task_mean = mean_of_task(model, task, person, count);
  assert(count > 0);
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(out.task_mean.size());
  int others = 0;
  for (int k = 0; k < static_cast<int>(model.tasks.size()); ++k) {
    if (k == task || !model.observed(person, k)) continue;
    int all = 0;
    offset += cell_of(model.completion.completed, person, k) - mean_of_task(model, k, -1, all);
    ++others;
  }
  out.task_mean_plus_offset = out.task_mean + (others ? Eigen::VectorXd(offset / others) : offset);
  return out;
}

}  // namespace keypose
