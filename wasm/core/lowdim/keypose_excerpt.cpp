#include "core/lowdim/keypose_excerpt.h"

#include <algorithm>

namespace keypose {

CycleRange keypose_excerpt(const std::vector<int>& keypose_frames, int frame_count, int keyposes) {
  if (keypose_frames.size() < 2) return CycleRange{0, frame_count - 1};
  const int last = std::min<int>(keyposes, static_cast<int>(keypose_frames.size())) - 1;
  return CycleRange{keypose_frames.front(), keypose_frames[last]};
}

}  // namespace keypose
