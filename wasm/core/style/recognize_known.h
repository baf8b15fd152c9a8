// Recognition of a known component (dissertation 4.4.1, eqs 4.2-4.3): which training task (task mode) or
// which training person (people mode) a probe segment is, assuming it is one of them.
#pragma once

#include <Eigen/Core>

#include "core/result.h"
#include "core/style/style_types.h"

namespace keypose {

// How the probe and a cluster are compared through a marker in the mode-q subdomain (docs/style-method.md).
enum class SubdomainMetric {
  // ‖B_{j,i} c_{j,i} − B_{j,i} s_k‖²: the probe as the model can express it against the cluster's segment,
  // on marker i's rows (eq. 4.2 as written: both sides multiplied back by S_q).
  kReconstruction,
  // ‖c_{j,i} − s_k‖²: in the coefficient space of S_q (TensorFaces' comparison of parameter vectors).
  kCoefficients,
};

struct RecognitionOptions {
  SubdomainMetric metric = SubdomainMetric::kReconstruction;
  // W of eq. 4.3, one weight per marker; empty: marker_level_weights() (the marker's level).
  Eigen::VectorXd marker_weights;
};

// probe: a style_vector of the model's length. mode: kTaskMode or kPeopleMode. For every marker i (an
// intra-cluster element) and every index j of the other mode the probe's mode-q coefficients are
// c_{j,i} = B_{j,i}⁺ d_i; the marker's distance to cluster k is min_j of the metric between c_{j,i} and
// s_k (row k of S_q), and k*(i) its nearest cluster (eq. 4.2). A cluster's score is the weighted share of
// markers whose nearest cluster it is, Σ_{i: k*(i)=k} w_i / Σ w_i (eq. 4.3, the maximised objective); the
// best score wins, ties go to the least weighted mean distance (KnownRecognition::variation). See
// docs/style-method.md. kInvalidArgument for a wrong mode, length or weight count, non-finite values or
// negative weights.
Result<KnownRecognition> recognize_known(const TensorModel& model, StyleMode mode,
                                         const Eigen::VectorXd& probe,
                                         const RecognitionOptions& options = {});

}  // namespace keypose
