// Recognition of an alien component (dissertation 4.4.2, eqs 4.4-4.5): the probe may be a task or a person
// the model has never seen; it is assigned to the categories whose trained range it falls in, or declared
// new.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/result.h"
#include "core/style/recognize_known.h"
#include "core/style/style_types.h"

namespace keypose {

struct AlienOptions {
  // ε_k = share·F_k and ε_Pr = share·F_Pr (section 4.5.2: 0.05 for new tasks and persons, 0.12 for task
  // recognition of known and unknown people).
  double threshold_share = 0.05;
  RecognitionOptions recognition;
};

// trained: F_k per category of the mode (trained_variation). F_Pr(k) is the probe's variation to category k
// (recognize_known). Category k admits the probe when the probe's range reaches the trained one from below:
// F_Pr(k) − ε_Pr ≤ F_k + ε_k (a probe closer to k than k's own other-cycle segments is admitted too). Of
// several, the one with the least variation F_Pr(k) is predicted; none admits: a new category.
// kInvalidArgument for a trained vector of the wrong size, non-positive trained values, a share outside
// [0, 1); recognize_known's errors otherwise.
Result<AlienRecognition> recognize_alien(const TensorModel& model, StyleMode mode,
                                         const Eigen::VectorXd& probe, const std::vector<double>& trained,
                                         const AlienOptions& options = {});

}  // namespace keypose
