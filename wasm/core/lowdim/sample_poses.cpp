#include "core/lowdim/sample_poses.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace keypose {

std::vector<int> keypose_frames_in_cycle(const std::vector<int>& keypose_frames, const CycleRange& cycle) {
  std::vector<int> out;
  for (int f : keypose_frames)
    if (f >= cycle.start_frame && f < cycle.end_frame) out.push_back(f);
  return out;
}

std::vector<int> uniform_frames_in_cycle(const CycleRange& cycle, int count, double phase) {
  std::vector<int> out;
  const int length = cycle.frame_count();
  if (count <= 0 || length <= 0) return out;
  phase = std::clamp(phase, 0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    const int offset = static_cast<int>(std::floor((i + phase) * length / count));
    out.push_back(cycle.start_frame + std::min(offset, length - 1));
  }
  return out;
}

MatrixRX gather_poses(const MatrixRX& positions, const std::vector<int>& frames, int first_frame) {
  MatrixRX out(static_cast<Eigen::Index>(frames.size()), positions.cols());
  for (size_t i = 0; i < frames.size(); ++i) {
    const int row = frames[i] - first_frame;
    assert(row >= 0 && row < positions.rows());
    out.row(static_cast<Eigen::Index>(i)) = positions.row(row);
  }
  return out;
}

}  // namespace keypose
