#include "core/style/build_task_model.h"

#include <string>

#include "core/body/body_model.h"
#include "core/style/cut_task_cell.h"

namespace keypose {
namespace {

constexpr const char* kName = "build_task_model: ";

int add_label(std::vector<std::string>& labels, const std::string& label) {
  const auto it = std::find(labels.begin(), labels.end(), label);
  if (it != labels.end()) return static_cast<int>(it - labels.begin());
  labels.push_back(label);
  return static_cast<int>(labels.size()) - 1;
}

}  // namespace

Result<TaskModel> build_task_model(const std::vector<TaskCell>& cells, const TaskSynthesisOptions& options) {
  if (cells.empty()) return make_error(ErrorCode::kEmptyInput, std::string(kName) + "no cells");
  const int frames = options.vector.frames;
  if (frames < 2)
    return make_error(
        ErrorCode::kInvalidArgument,
        kName + std::string("frames per segment must be 2 or more, not ") + std::to_string(frames));
  TaskModel model;
  model.frames_per_segment = frames;
  std::vector<std::pair<int, int>> index(cells.size());
  for (size_t c = 0; c < cells.size(); ++c) {
    const TaskCell& cell = cells[c];
    const std::string where = kName + std::string("cell ") + std::to_string(c);
    if (cell.person.empty() || cell.task.empty())
      return make_error(ErrorCode::kInvalidArgument, where + " has no person or no task label");
    if (cell.posture.cols() != 3 * kBodyMarkerCount || cell.posture.rows() < 2)
      return make_error(ErrorCode::kInvalidArgument, where + " ('" + cell.person + "' / '" + cell.task +
                                                         "') is " + std::to_string(cell.posture.rows()) +
                                                         " by " + std::to_string(cell.posture.cols()) +
                                                         ", not at least 2 frames by 99");
    if (!cell.posture.allFinite())
      return make_error(ErrorCode::kInvalidArgument, where + " has non-finite values");
    index[c] = {add_label(model.people, cell.person), add_label(model.tasks, cell.task)};
  }
  const int people = model.people_count();
  const int tasks = static_cast<int>(model.tasks.size());
  const int length = frames * 3 * kBodyMarkerCount;
  Tensor3 data(length, people, tasks);
  model.cell_frames.assign(static_cast<size_t>(people) * tasks, 0);
  std::vector<bool> observed(model.cell_frames.size(), false);
  for (size_t c = 0; c < cells.size(); ++c) {
    const auto [j, k] = index[c];
    const size_t at = j + static_cast<size_t>(people) * k;
    if (observed[at])
      return make_error(ErrorCode::kInvalidArgument, kName + std::string("two cells of task '") +
                                                         model.tasks[k] + "' by '" + model.people[j] + "'");
    observed[at] = true;
    model.cell_frames[at] = static_cast<int>(cells[c].posture.rows());
    const Eigen::VectorXd v = task_cell_vector(cells[c].posture, frames);
    for (int i = 0; i < length; ++i) data(i, j, k) = v[i];
  }
  model.task_frames.assign(tasks, 0.0);
  std::vector<int> task_count(tasks, 0), person_count(people, 0);
  for (const auto& [j, k] : index) {
    model.task_frames[k] += model.cell_frames[j + static_cast<size_t>(people) * k];
    ++task_count[k];
  }
  for (int k = 0; k < tasks; ++k) model.task_frames[k] /= task_count[k];
  model.tempo.assign(people, 0.0);
  for (const auto& [j, k] : index) {
    model.tempo[j] += model.cell_frames[j + static_cast<size_t>(people) * k] / model.task_frames[k];
    ++person_count[j];
  }
  for (int j = 0; j < people; ++j) model.tempo[j] /= person_count[j];
  auto completion = complete_tensor(data, observed, options.completion);
  if (!completion) return make_error(completion.error().code, kName + completion.error().message);
  model.completion = std::move(completion).value();
  return model;
}

}  // namespace keypose
