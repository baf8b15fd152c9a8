#include "core/style/recognize_known.h"

#include <algorithm>
#include <limits>
#include <string>

#include "core/body/body_model.h"
#include "core/style/marker_level_weights.h"

namespace keypose {

Result<KnownRecognition> recognize_known(const TensorModel& model, StyleMode mode,
                                         const Eigen::VectorXd& probe, const RecognitionOptions& options) {
  if (mode != kTaskMode && mode != kPeopleMode)
    return make_error(ErrorCode::kInvalidArgument,
                      "recognize_known: mode must be the task or the people mode");
  const int frames = model.frames_per_segment;
  const int width = 3 * kBodyMarkerCount;
  if (frames < 2 || probe.size() != static_cast<Eigen::Index>(frames) * width)
    return make_error(ErrorCode::kInvalidArgument,
                      "recognize_known: probe has " + std::to_string(probe.size()) +
                          " values, the model expects " + std::to_string(frames * width));
  if (!probe.allFinite())
    return make_error(ErrorCode::kInvalidArgument, "recognize_known: probe has non-finite values");
  const Eigen::VectorXd weights =
      options.marker_weights.size() ? options.marker_weights : marker_level_weights();
  if (weights.size() != kBodyMarkerCount || !weights.allFinite() || (weights.array() < 0).any() ||
      !(weights.sum() > 0))
    return make_error(ErrorCode::kInvalidArgument,
                      "recognize_known: marker weights must be 33 non-negative numbers, not all zero");

  const ModeSubspace& sub = model.subspace(mode);
  const Eigen::MatrixXd& clusters = sub.cluster_coefficients;
  const int cluster_count = static_cast<int>(clusters.rows());
  const int others = static_cast<int>(sub.projectors.size()) / kBodyMarkerCount;
  const double total_weight = weights.sum();
  const bool reconstruction = options.metric == SubdomainMetric::kReconstruction;

  KnownRecognition out;
  out.scores.assign(cluster_count, 0.0);
  out.variation.assign(cluster_count, 0.0);
  out.nearest_cluster.assign(kBodyMarkerCount, -1);
  Eigen::VectorXd marker(3 * frames);
  Eigen::VectorXd distance(cluster_count);
  for (int m = 0; m < kBodyMarkerCount; ++m) {
    for (int l = 0; l < frames; ++l) marker.segment<3>(3 * l) = probe.segment<3>(l * width + 3 * m);
    distance.setConstant(std::numeric_limits<double>::infinity());
    for (int j = 0; j < others; ++j) {
      const size_t block = static_cast<size_t>(j) * kBodyMarkerCount + m;
      const Eigen::VectorXd c = sub.projectors[block] * marker;
      for (int k = 0; k < cluster_count; ++k) {
        const Eigen::VectorXd difference = clusters.row(k).transpose() - c;
        const double d =
            reconstruction ? difference.dot(sub.grams[block] * difference) : difference.squaredNorm();
        distance[k] = std::min(distance[k], d);
      }
    }
    Eigen::Index nearest = 0;
    distance.minCoeff(&nearest);
    out.nearest_cluster[m] = static_cast<int>(nearest);
    out.scores[nearest] += weights[m] / total_weight;
    for (int k = 0; k < cluster_count; ++k) out.variation[k] += weights[m] * distance[k] / total_weight;
  }
  for (int k = 0; k < cluster_count; ++k) {
    if (out.predicted < 0 || out.scores[k] > out.scores[out.predicted] ||
        (out.scores[k] == out.scores[out.predicted] && out.variation[k] < out.variation[out.predicted]))
      out.predicted = k;
  }
  return out;
}

}  // namespace keypose
