// The plain baseline of the style experiments: the training segment nearest to the probe on the same
// normalised, resampled vectors, without the tensor.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/result.h"
#include "core/style/style_types.h"

namespace keypose {

struct NearestNeighbour {
  int predicted = -1;             // index into model.labels(mode)
  std::vector<double> distances;  // per cluster: the Euclidean distance to its nearest training segment
};

// The training segments are the recorded columns of model.data (model.observed; a completed cell is not one).
// kInvalidArgument for a wrong mode or length.
Result<NearestNeighbour> nearest_neighbour(const TensorModel& model, StyleMode mode,
                                           const Eigen::VectorXd& probe);

}  // namespace keypose
