#include "core/style/trained_variation.h"

#include <algorithm>
#include <string>

namespace keypose {

Result<std::vector<double>> trained_variation(const TensorModel& model, StyleMode mode,
                                              const std::vector<StyleSample>& validation,
                                              const RecognitionOptions& options, TrainedStatistic statistic) {
  const std::vector<std::string>& labels = model.labels(mode);
  std::vector<double> sum(labels.size(), 0.0);
  std::vector<int> count(labels.size(), 0);
  for (size_t s = 0; s < validation.size(); ++s) {
    const std::string& label = mode == kPeopleMode ? validation[s].person : validation[s].task;
    const auto it = std::find(labels.begin(), labels.end(), label);
    if (it == labels.end()) continue;
    const size_t k = it - labels.begin();
    auto known = recognize_known(model, mode, validation[s].vector, options);
    if (!known)
      return make_error(known.error().code, "trained_variation: validation segment " + std::to_string(s) +
                                                ": " + known.error().message);
    sum[k] = statistic == TrainedStatistic::kMean ? sum[k] + known->variation[k]
                                                  : std::max(sum[k], known->variation[k]);
    ++count[k];
  }
  for (size_t k = 0; k < labels.size(); ++k) {
    if (count[k] == 0)
      return make_error(ErrorCode::kNotEnoughData, "trained_variation: no segment of '" + labels[k] +
                                                       "' from another cycle to set its trained value");
    if (statistic == TrainedStatistic::kMean) sum[k] /= count[k];
  }
  return sum;
}

}  // namespace keypose
