#include "core/archive/nearest_poses.h"

#include <algorithm>
#include <cmath>

#include "core/body/body_model.h"

namespace keypose {
namespace {

bool is_lower_body(int marker) {
  const BodyModel& model = body_model();
  for (int m = marker; m != kBodyCenter; m = model.markers[m].parent) {
    const std::string& name = model.markers[m].name;
    if (name == "LFWT" || name == "RFWT" || name == "LBWT" || name == "RBWT") return true;
  }
  return false;
}

double distance(const PoseDescriptor& a, const PoseDescriptor& b, const std::vector<bool>& slots) {
  double sum = 0;
  for (int s = 0; s < kPoseDescriptorMarkers; ++s) {
    if (!slots[s]) continue;
    for (int c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a[3 * s + c]) - b[3 * s + c];
      sum += d * d;
    }
  }
  return std::sqrt(sum);
}

}  // namespace

std::vector<bool> pose_region_slots(PoseRegion region) {
  std::vector<bool> slots(kPoseDescriptorMarkers, true);
  if (region == PoseRegion::kWholeBody) return slots;
  const auto& markers = pose_descriptor_markers();
  for (int s = 0; s < kPoseDescriptorMarkers; ++s)
    slots[s] = is_lower_body(markers[s]) == (region == PoseRegion::kLowerBody);
  return slots;
}

std::vector<PoseMatch> nearest_poses(const PoseDescriptor& query,
                                     const std::vector<PoseDescriptor>& candidates,
                                     const NearestPoseOptions& options) {
  if (options.k <= 0) return {};
  const std::vector<bool> slots = pose_region_slots(options.region);
  const PoseDescriptor mirror = mirror_pose_descriptor(query);
  std::vector<PoseMatch> all;
  all.reserve(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    PoseMatch m{static_cast<int>(i), distance(query, candidates[i], slots), false};
    if (options.mirror) {
      const double d = distance(mirror, candidates[i], slots);
      if (d < m.distance) m = {static_cast<int>(i), d, true};
    }
    all.push_back(m);
  }
  const std::size_t k = std::min(all.size(), static_cast<std::size_t>(options.k));
  auto closer = [](const PoseMatch& a, const PoseMatch& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.index < b.index;
  };
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k), all.end(), closer);
  all.resize(k);
  return all;
}

}  // namespace keypose
