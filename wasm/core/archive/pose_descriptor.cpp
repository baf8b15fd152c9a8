#include "core/archive/pose_descriptor.h"

#include <cassert>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "core/body/body_model.h"

namespace keypose {
namespace {

constexpr double kRestHeightM = 1.75;  // fit_upright_and_scale's standing height of the rest pose

std::array<int, kPoseDescriptorMarkers> make_markers() {
  const BodyModel& model = body_model();
  std::array<int, kPoseDescriptorMarkers> out{};
  int slot = 0;
  for (int m = 0; m < kBodyMarkerCount; ++m)
    if (model.markers[m].name != "LTHI") out[slot++] = m;
  assert(slot == kPoseDescriptorMarkers);
  return out;
}

std::array<int, kPoseDescriptorMarkers> make_mirror_slots() {
  const BodyModel& model = body_model();
  const auto& markers = pose_descriptor_markers();
  std::array<int, kPoseDescriptorMarkers> out{};
  for (int s = 0; s < kPoseDescriptorMarkers; ++s) {
    std::string name = model.markers[markers[s]].name;
    if (name[0] == 'L' || name[0] == 'R') {
      const std::string other = (name[0] == 'L' ? "R" : "L") + name.substr(1);
      if (model.index_of(other) >= 0) name = other;
    }
    out[s] = s;
    for (int t = 0; t < kPoseDescriptorMarkers; ++t)
      if (model.markers[markers[t]].name == name) out[s] = t;
  }
  return out;
}

Eigen::Vector3d marker(const BodyMotion& motion, int frame, int m) {
  return motion.positions.block<1, 3>(frame, 3 * m).cast<double>().transpose();
}

Eigen::Vector3d mean_of(const BodyMotion& motion, int frame, std::initializer_list<const char*> names) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const char* name : names) sum += marker(motion, frame, body_model().index_of(name));
  return sum / static_cast<double>(names.size());
}

}  // namespace

const std::array<int, kPoseDescriptorMarkers>& pose_descriptor_markers() {
  static const auto markers = make_markers();
  return markers;
}

const std::array<int, kPoseDescriptorMarkers>& pose_descriptor_mirror_slots() {
  static const auto slots = make_mirror_slots();
  return slots;
}

double pose_descriptor_body_height(const BodyMotion& motion) {
  const double h = motion.mapping.height_m;
  return std::isfinite(h) && h > 0 ? h : kRestHeightM;
}

PoseDescriptor pose_descriptor(const BodyMotion& motion, int frame, double body_height_m) {
  assert(frame >= 0 && frame < motion.positions.rows() && body_height_m > 0);
  assert(motion.positions.cols() == 3 * kBodyMarkerCount);
  const Eigen::Vector3d centre = mean_of(motion, frame, {"LFWT", "RFWT", "LBWT", "RBWT"});
  // Two estimates of the pelvis's front, flattened onto the floor: front minus back waist markers, and the
  // up axis crossed with the left-to-right hip axis (Y = Z × X). Their sum is steadier than either.
  Eigen::Vector3d front = mean_of(motion, frame, {"LFWT", "RFWT"}) - mean_of(motion, frame, {"LBWT", "RBWT"});
  Eigen::Vector3d right = mean_of(motion, frame, {"RFWT", "RBWT"}) - mean_of(motion, frame, {"LFWT", "LBWT"});
  front.z() = 0;
  right.z() = 0;
  Eigen::Vector3d forward = front + Eigen::Vector3d::UnitZ().cross(right);
  if (!(forward.norm() > 1e-9)) forward = Eigen::Vector3d::UnitY();
  forward.normalize();
  const Eigen::Vector3d side(forward.y(), -forward.x(), 0);  // forward × Z: the performer's right

  PoseDescriptor out{};
  const auto& markers = pose_descriptor_markers();
  for (int s = 0; s < kPoseDescriptorMarkers; ++s) {
    const Eigen::Vector3d p = (marker(motion, frame, markers[s]) - centre) / body_height_m;
    const double values[3] = {p.dot(side), p.dot(forward), p.z()};
    for (int a = 0; a < 3; ++a)
      out[3 * s + a] = std::isfinite(values[a]) ? static_cast<float>(values[a]) : 0.f;
  }
  return out;
}

PoseDescriptor mirror_pose_descriptor(const PoseDescriptor& descriptor) {
  const auto& partner = pose_descriptor_mirror_slots();
  PoseDescriptor out{};
  for (int s = 0; s < kPoseDescriptorMarkers; ++s) {
    out[3 * s] = -descriptor[3 * partner[s]];
    out[3 * s + 1] = descriptor[3 * partner[s] + 1];
    out[3 * s + 2] = descriptor[3 * partner[s] + 2];
  }
  return out;
}

}  // namespace keypose
