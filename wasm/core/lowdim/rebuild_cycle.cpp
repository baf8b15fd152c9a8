#include "core/lowdim/rebuild_cycle.h"

#include <algorithm>
#include <string>

#include "core/lowdim/reconstruct_motion.h"

namespace keypose {

Result<CycleRebuild> rebuild_cycle(const PrototypeComparison& comparison, int take_index,
                                   const std::vector<int>& dims, bool keep_frames) {
  if (take_index < 0 || take_index >= static_cast<int>(comparison.takes.size()))
    return make_error(ErrorCode::kInvalidArgument, "rebuild_cycle: take " + std::to_string(take_index) +
                                                       " is outside the comparison's " +
                                                       std::to_string(comparison.takes.size()) + " takes");
  if (dims.empty()) return make_error(ErrorCode::kInvalidArgument, "rebuild_cycle: no dimensions asked");
  for (int d : dims)
    if (d < 1 || d > comparison.max_dims)
      return make_error(ErrorCode::kInvalidArgument, "rebuild_cycle: dims " + std::to_string(d) +
                                                         " is outside 1.." +
                                                         std::to_string(comparison.max_dims));
  const TakeComparison& take = comparison.takes[take_index];
  const int most = *std::max_element(dims.begin(), dims.end());
  auto k = project_motion(comparison.keypose_prototype, take.normalized, most);
  if (!k) return k.error();
  auto u = project_motion(comparison.uniform_prototype, take.normalized, most);
  if (!u) return u.error();

  CycleRebuild out;
  out.dims = dims;
  out.errors.resize(dims.size());
  if (keep_frames) out.keypose.resize(dims.size()), out.uniform.resize(dims.size());
  // One buffer per prototype, grown a dimension at a time from the mean pose.
  MatrixRX k_rebuilt = MatrixRX::Zero(take.normalized.rows(), take.normalized.cols()).rowwise() +
                       comparison.keypose_prototype.mean.transpose();
  MatrixRX u_rebuilt = MatrixRX::Zero(take.normalized.rows(), take.normalized.cols()).rowwise() +
                       comparison.uniform_prototype.mean.transpose();
  for (int d = 1; d <= most; ++d) {
    add_dimension(comparison.keypose_prototype, *k, most, d, k_rebuilt);
    add_dimension(comparison.uniform_prototype, *u, most, d, u_rebuilt);
    if (std::find(dims.begin(), dims.end(), d) == dims.end()) continue;
    auto ek = reconstruction_error(take.normalized, k_rebuilt);
    if (!ek) return ek.error();
    auto eu = reconstruction_error(take.normalized, u_rebuilt);
    if (!eu) return eu.error();
    DimsErrors errors;
    errors.keypose = *ek;
    errors.uniform = *eu;
    errors.keypose_link_deviation = mean_link_length_deviation(k_rebuilt);
    errors.uniform_link_deviation = mean_link_length_deviation(u_rebuilt);
    for (size_t i = 0; i < dims.size(); ++i) {
      if (dims[i] != d) continue;
      out.errors[i] = errors;
      if (keep_frames) out.keypose[i] = k_rebuilt, out.uniform[i] = u_rebuilt;
    }
  }
  return out;
}

}  // namespace keypose
