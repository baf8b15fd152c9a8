#include "core/style/nearest_neighbour.h"

#include <algorithm>
#include <limits>
#include <string>

namespace keypose {

Result<NearestNeighbour> nearest_neighbour(const TensorModel& model, StyleMode mode,
                                           const Eigen::VectorXd& probe) {
  if (mode != kTaskMode && mode != kPeopleMode)
    return make_error(ErrorCode::kInvalidArgument,
                      "nearest_neighbour: mode must be the task or the people mode");
  const int length = model.data.dims[0], people = model.data.dims[1], tasks = model.data.dims[2];
  if (probe.size() != length)
    return make_error(ErrorCode::kInvalidArgument,
                      "nearest_neighbour: probe has " + std::to_string(probe.size()) +
                          " values, the model expects " + std::to_string(length));
  NearestNeighbour out;
  out.distances.assign(mode == kPeopleMode ? people : tasks, std::numeric_limits<double>::infinity());
  for (int j = 0; j < people; ++j)
    for (int k = 0; k < tasks; ++k) {
      // Only recorded segments: a completed cell is the model's, not a training segment.
      if (!model.observed.empty() && !model.observed[j + static_cast<size_t>(people) * k]) continue;
      const Eigen::Map<const Eigen::VectorXd> column(
          &model.data.values[static_cast<size_t>(length) * (j + people * k)], length);
      const double d = (column - probe).norm();
      double& best = out.distances[mode == kPeopleMode ? j : k];
      best = std::min(best, d);
    }
  for (int c = 0; c < static_cast<int>(out.distances.size()); ++c)
    if (out.predicted < 0 || out.distances[c] < out.distances[out.predicted]) out.predicted = c;
  return out;
}

}  // namespace keypose
