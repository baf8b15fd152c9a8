// The trained values F_k of alien recognition (dissertation 4.4.2, eq. 4.4): how far segments of each
// training category, taken from a different cycle than the tensor's, lie from their own category.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/style/recognize_known.h"
#include "core/style/style_types.h"

namespace keypose {

// Which value of a category's other-cycle segments is its trained value.
enum class TrainedStatistic {
  kMean,     // the mean: one value per category, as eq. 4.4 writes it (default)
  kLargest,  // the upper end of their range: admits more known probes, detects fewer new ones
};

// validation: segments from other cycles, labelled with the model's labels of the mode (person for
// kPeopleMode, task for kTaskMode). F_k is the mean over the validation segments of category k of their
// recognize_known variation to k (the weighted mean per-marker distance in the tensor subdomain), or their
// largest with TrainedStatistic::kLargest.
// Segments whose label is not a category of the model are ignored. kNotEnoughData (naming the category) when
// a category has no validation segment; recognize_known's errors otherwise.
Result<std::vector<double>> trained_variation(const TensorModel& model, StyleMode mode,
                                              const std::vector<StyleSample>& validation,
                                              const RecognitionOptions& options = {},
                                              TrainedStatistic statistic = TrainedStatistic::kMean);

}  // namespace keypose
