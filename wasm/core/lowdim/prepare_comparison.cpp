#include "core/lowdim/prepare_comparison.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/body/body_model.h"
#include "core/lowdim/keypose_excerpt.h"
#include "core/lowdim/sample_poses.h"

namespace keypose {
namespace {

Error take_error(const LowDimTake& take, const Error& e) {
  return make_error(e.code, "take '" + take.name + "': " + e.message);
}

MatrixRX stack(const std::vector<MatrixRX>& parts) {
  Eigen::Index rows = 0;
  for (const auto& p : parts) rows += p.rows();
  MatrixRX out(rows, parts.empty() ? 0 : parts.front().cols());
  Eigen::Index at = 0;
  for (const auto& p : parts) {
    out.middleRows(at, p.rows()) = p;
    at += p.rows();
  }
  return out;
}

Result<TakeComparison> prepare_take(const LowDimTake& take, const LowDimOptions& options) {
  TakeComparison out;
  out.name = take.name;
  if (take.positions.cols() != 3 * kBodyMarkerCount)
    return make_error(ErrorCode::kInvalidArgument,
                      "positions are " + std::to_string(take.positions.cols()) + " wide, expected 3·33");
  const int frame_count = static_cast<int>(take.positions.rows());
  if (take.cycle) {
    out.cycle = *take.cycle;
    out.cycle_source = CycleSource::kMarked;
    if (out.cycle.start_frame < 0 || out.cycle.end_frame > take.positions.rows() ||
        out.cycle.frame_count() < 2)
      return make_error(ErrorCode::kInvalidArgument, "cycle " + std::to_string(out.cycle.start_frame) + ".." +
                                                         std::to_string(out.cycle.end_frame) +
                                                         " is not within the take's " +
                                                         std::to_string(take.positions.rows()) + " frames");
  } else if (take.excerpt_keyposes > 0) {
    out.cycle = keypose_excerpt(take.keypose_frames, frame_count, take.excerpt_keyposes);
    out.cycle_source = CycleSource::kExcerpt;
  } else {
    auto cycles = find_cycle(take.positions, take.keypose_frames, options.cycle);
    // No repeat (or too few keyposes to see one): the excerpt stands for the take, said in its cycle_source.
    if (!cycles && cycles.error().code == ErrorCode::kNotEnoughData && options.excerpt_without_cycle > 0) {
      out.cycle = keypose_excerpt(take.keypose_frames, frame_count, options.excerpt_without_cycle);
      out.cycle_source = CycleSource::kExcerpt;
    } else {
      if (!cycles) return cycles.error();
      if (options.cycle_index < 0 || options.cycle_index >= static_cast<int>(cycles->cycles.size()))
        return make_error(ErrorCode::kNotEnoughData, "cycle " + std::to_string(options.cycle_index) +
                                                         " asked, " + std::to_string(cycles->cycles.size()) +
                                                         " complete cycles found");
      out.cycle = cycles->cycles[options.cycle_index];
      out.cycle_period = cycles->period;
      out.cycle_score = cycles->score;
    }
  }
  out.keypose_frames = keypose_frames_in_cycle(take.keypose_frames, out.cycle);
  if (out.keypose_frames.empty())
    return make_error(ErrorCode::kNotEnoughData, "no keypose in the cycle " +
                                                     std::to_string(out.cycle.start_frame) + ".." +
                                                     std::to_string(out.cycle.end_frame));
  out.uniform_frames =
      uniform_frames_in_cycle(out.cycle, static_cast<int>(out.keypose_frames.size()), options.uniform_phase);
  auto normalized = normalize_motion(
      take.positions.middleRows(out.cycle.start_frame, out.cycle.frame_count()), options.normalize);
  if (!normalized) return normalized.error();
  out.normalized = std::move(normalized).value();
  return out;
}

}  // namespace

Result<PrototypeComparison> prepare_comparison(const std::vector<LowDimTake>& takes,
                                               const LowDimOptions& options) {
  if (takes.empty()) return make_error(ErrorCode::kEmptyInput, "prepare_comparison: no takes");
  if (options.max_dims < 1)
    return make_error(ErrorCode::kInvalidArgument, "prepare_comparison: max_dims must be at least 1");
  if (!(options.uniform_phase >= 0 && options.uniform_phase < 1))
    return make_error(ErrorCode::kInvalidArgument, "prepare_comparison: uniform_phase must be in [0, 1)");

  PrototypeComparison out;
  out.approach = options.approach;
  std::vector<MatrixRX> keypose_poses, uniform_poses;
  for (const LowDimTake& take : takes) {
    auto prepared = prepare_take(take, options);
    if (!prepared) return take_error(take, prepared.error());
    const int first = prepared->cycle.start_frame;
    keypose_poses.push_back(gather_poses(prepared->normalized, prepared->keypose_frames, first));
    uniform_poses.push_back(gather_poses(prepared->normalized, prepared->uniform_frames, first));
    out.takes.push_back(std::move(prepared).value());
  }
  auto keypose_prototype = build_eigen_prototype(stack(keypose_poses), options.approach);
  if (!keypose_prototype) return keypose_prototype.error();
  auto uniform_prototype = build_eigen_prototype(stack(uniform_poses), options.approach);
  if (!uniform_prototype) return uniform_prototype.error();
  out.keypose_prototype = std::move(keypose_prototype).value();
  out.uniform_prototype = std::move(uniform_prototype).value();
  out.max_dims =
      std::min({options.max_dims, out.keypose_prototype.max_dims(), out.uniform_prototype.max_dims()});

  const std::vector<double> rho_k = explained_variance(out.keypose_prototype);
  const std::vector<double> rho_u = explained_variance(out.uniform_prototype);
  out.rho_keypose.assign(rho_k.begin(), rho_k.begin() + out.max_dims);
  out.rho_uniform.assign(rho_u.begin(), rho_u.begin() + out.max_dims);
  return out;
}

}  // namespace keypose
