#include "core/style/build_tensor_model.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/QR>

#include "core/body/body_model.h"
#include "core/style/mode_product.h"

namespace keypose {
namespace {

int index_of(std::vector<std::string>& labels, const std::string& label) {
  const auto it = std::find(labels.begin(), labels.end(), label);
  if (it != labels.end()) return static_cast<int>(it - labels.begin());
  labels.push_back(label);
  return static_cast<int>(labels.size()) - 1;
}

// The per-marker projectors of recognition mode q (1 people, 2 task).
ModeSubspace mode_subspace(const Hosvd& h, int q, int frames, double threshold) {
  const int other = q == kPeopleMode ? kTaskMode : kPeopleMode;
  // B = Q ×1 S_position ×other S_other: positions by (people or rank) by (rank or tasks).
  const Tensor3 basis = mode_product(mode_product(h.core, h.factors[0], 0), h.factors[other], other);
  const int rank = basis.dims[q];
  const int others = basis.dims[other];
  const int width = 3 * kBodyMarkerCount;
  ModeSubspace out;
  out.cluster_coefficients = h.factors[q];
  out.projectors.resize(static_cast<size_t>(others) * kBodyMarkerCount);
  out.grams.resize(out.projectors.size());
  Eigen::MatrixXd block(3 * frames, rank);
  for (int j = 0; j < others; ++j)
    for (int m = 0; m < kBodyMarkerCount; ++m) {
      for (int l = 0; l < frames; ++l)
        for (int a = 0; a < 3; ++a)
          for (int c = 0; c < rank; ++c) {
            const int position = l * width + 3 * m + a;
            block(3 * l + a, c) = q == kTaskMode ? basis(position, j, c) : basis(position, c, j);
          }
      Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
      cod.setThreshold(threshold);
      cod.compute(block);
      out.projectors[static_cast<size_t>(j) * kBodyMarkerCount + m] = cod.pseudoInverse();
      out.grams[static_cast<size_t>(j) * kBodyMarkerCount + m] = block.transpose() * block;
    }
  return out;
}

}  // namespace

Result<TensorModel> build_tensor_model(const std::vector<StyleSample>& samples,
                                       const TensorModelOptions& options) {
  if (samples.empty()) return make_error(ErrorCode::kEmptyInput, "build_tensor_model: no segments");
  const Eigen::Index length = samples[0].vector.size();
  const int width = 3 * kBodyMarkerCount;
  if (length == 0 || length % width != 0 || length / width < 2)
    return make_error(ErrorCode::kInvalidArgument, "build_tensor_model: segment 0 has " +
                                                       std::to_string(length) +
                                                       " values, not frames·99 with at least two frames");
  TensorModel model;
  model.frames_per_segment = static_cast<int>(length / width);
  std::vector<std::pair<int, int>> cells;
  for (size_t s = 0; s < samples.size(); ++s) {
    const StyleSample& sample = samples[s];
    const std::string where = "build_tensor_model: segment " + std::to_string(s);
    if (sample.vector.size() != length)
      return make_error(ErrorCode::kInvalidArgument, where + " has " + std::to_string(sample.vector.size()) +
                                                         " values, segment 0 has " + std::to_string(length));
    if (!sample.vector.allFinite())
      return make_error(ErrorCode::kInvalidArgument, where + " has non-finite values");
    if (sample.person.empty() || sample.task.empty())
      return make_error(ErrorCode::kInvalidArgument, where + " has no person or no task label");
    cells.push_back({index_of(model.people, sample.person), index_of(model.tasks, sample.task)});
  }
  const int people = static_cast<int>(model.people.size());
  const int tasks = static_cast<int>(model.tasks.size());
  model.data = Tensor3(static_cast<int>(length), people, tasks);
  std::vector<int> filled(static_cast<size_t>(people) * tasks, -1);
  for (size_t s = 0; s < samples.size(); ++s) {
    const auto [j, k] = cells[s];
    int& cell = filled[static_cast<size_t>(j) * tasks + k];
    if (cell >= 0)
      return make_error(ErrorCode::kInvalidArgument, "build_tensor_model: segments " + std::to_string(cell) +
                                                         " and " + std::to_string(s) + " are both task '" +
                                                         model.tasks[k] + "' by '" + model.people[j] + "'");
    cell = static_cast<int>(s);
    for (Eigen::Index i = 0; i < length; ++i) model.data(static_cast<int>(i), j, k) = samples[s].vector[i];
  }
  model.observed.assign(filled.size(), false);
  for (int k = 0; k < tasks; ++k)
    for (int j = 0; j < people; ++j) {
      const bool present = filled[static_cast<size_t>(j) * tasks + k] >= 0;
      model.observed[j + static_cast<size_t>(people) * k] = present;
      if (present || options.complete_missing) continue;
      return make_error(ErrorCode::kNotEnoughData, "build_tensor_model: no segment of task '" +
                                                       model.tasks[k] + "' by '" + model.people[j] + "'");
    }
  if (std::find(model.observed.begin(), model.observed.end(), false) != model.observed.end()) {
    auto completed = complete_tensor(model.data, model.observed, options.completion);
    if (!completed)
      return make_error(completed.error().code, "build_tensor_model: " + completed.error().message);
    model.filled_cells = completed->filled;
    model.data = std::move(completed->completed);
  }
  auto h = hosvd(model.data, options.hosvd);
  if (!h) return make_error(h.error().code, "build_tensor_model: " + h.error().message);
  model.hosvd = std::move(h).value();
  model.people_subspace =
      mode_subspace(model.hosvd, kPeopleMode, model.frames_per_segment, options.pseudo_inverse_threshold);
  model.task_subspace =
      mode_subspace(model.hosvd, kTaskMode, model.frames_per_segment, options.pseudo_inverse_threshold);
  return model;
}

}  // namespace keypose
