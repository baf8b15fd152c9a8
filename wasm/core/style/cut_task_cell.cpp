#include "core/style/cut_task_cell.h"

#include "core/style/resample_segment.h"

namespace keypose {

Result<TaskCell> cut_task_cell(const MatrixRX& p, int start, int end, const std::string& person,
                               const std::string& task, const StyleVectorOptions& options) {
  if (person.empty() || task.empty())
    return make_error(ErrorCode::kInvalidArgument, "cut_task_cell: a cell needs a person and a task");
  if (start < 0 || end >= p.rows() || end <= start)
    return make_error(ErrorCode::kInvalidArgument,
                      "cut_task_cell: segment frames " + std::to_string(start) + ".." + std::to_string(end) +
                          " of '" + person + "' / '" + task +
                          "' are not a range of at least two frames inside the take's " +
                          std::to_string(p.rows()) + " frames");
  auto normalised = normalize_motion(p.middleRows(start, end - start + 1), options.normalize);
  if (!normalised) return normalised.error();
  return TaskCell{person, task, std::move(normalised).value()};
}

Eigen::VectorXd task_cell_vector(const MatrixRX& posture, int frames) {
  const MatrixRX resampled = resample_segment(posture, frames);
  return Eigen::Map<const Eigen::VectorXd>(resampled.data(), resampled.size());
}

}  // namespace keypose
