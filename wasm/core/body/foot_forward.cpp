#include "core/body/foot_forward.h"

namespace keypose {

Eigen::Vector3d foot_forward(const std::vector<Eigen::Vector3d>& foot, const Eigen::Vector3d& leg,
                             const Eigen::Vector3d& up) {
  if (foot.size() < 2) return Eigen::Vector3d::Zero();
  auto across = [&](const Eigen::Vector3d& p) {
    Eigen::Vector3d d = p - leg;
    return Eigen::Vector3d(d - d.dot(up) * up);
  };
  std::size_t nearest = 0, farthest = 0;
  for (std::size_t i = 1; i < foot.size(); ++i) {
    if (across(foot[i]).norm() < across(foot[nearest]).norm()) nearest = i;
    if (across(foot[i]).norm() > across(foot[farthest]).norm()) farthest = i;
  }
  return across(foot[farthest]) - across(foot[nearest]);
}

Eigen::Vector3d foot_forward_from_heights(const std::vector<Eigen::Vector3d>& foot,
                                          const Eigen::Vector3d& up) {
  if (foot.size() < 2) return Eigen::Vector3d::Zero();
  std::size_t top = 0;
  for (std::size_t i = 1; i < foot.size(); ++i)
    if (foot[i].dot(up) > foot[top].dot(up)) top = i;
  return foot_forward(foot, foot[top], up);
}

}  // namespace keypose
