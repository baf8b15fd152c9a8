#include "core/style/recognize_alien.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace keypose {

Result<AlienRecognition> recognize_alien(const TensorModel& model, StyleMode mode,
                                         const Eigen::VectorXd& probe, const std::vector<double>& trained,
                                         const AlienOptions& options) {
  const double f = options.threshold_share;
  if (!(f >= 0 && f < 1))
    return make_error(ErrorCode::kInvalidArgument,
                      "recognize_alien: threshold share " + std::to_string(f) + " is outside [0, 1)");
  const size_t clusters = model.labels(mode).size();
  if (trained.size() != clusters)
    return make_error(ErrorCode::kInvalidArgument, "recognize_alien: " + std::to_string(trained.size()) +
                                                       " trained values for " + std::to_string(clusters) +
                                                       " categories");
  for (size_t k = 0; k < clusters; ++k)
    if (!(trained[k] > 0) || !std::isfinite(trained[k]))
      return make_error(ErrorCode::kInvalidArgument, "recognize_alien: trained value of category " +
                                                         std::to_string(k) + " is not positive");
  auto known = recognize_known(model, mode, probe, options.recognition);
  if (!known) return known.error();

  AlienRecognition out;
  out.variation = known->variation;
  for (size_t k = 0; k < clusters; ++k) {
    out.ratio.push_back(out.variation[k] / trained[k]);
    const double epsilon_k = f * trained[k], epsilon_pr = f * out.variation[k];
    if (out.variation[k] - epsilon_pr <= trained[k] + epsilon_k) out.accepted.push_back(static_cast<int>(k));
  }
  std::sort(out.accepted.begin(), out.accepted.end(),
            [&](int a, int b) { return out.variation[a] < out.variation[b]; });
  out.new_category = out.accepted.empty();
  out.predicted = out.new_category ? -1 : out.accepted.front();
  return out;
}

}  // namespace keypose
