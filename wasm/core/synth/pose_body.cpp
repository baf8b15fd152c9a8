#include "core/synth/pose_body.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace keypose {
namespace {

// The rigid part of the body whose rotation carries a marker's offset from its parent.
enum Segment {
  kPelvis,
  kChest,
  kHead,
  kRUpperArm,
  kRForearm,
  kLUpperArm,
  kLForearm,
  kRThigh,
  kRShank,
  kRFoot,
  kLThigh,
  kLShank,
  kLFoot,
  kSegmentCount
};

struct MarkerRole {
  const char* name;
  Segment segment;
  double BodyProportions::*ratio;  // nullptr: height only
};

const MarkerRole kRoles[] = {
    {"LFHD", kHead, &BodyProportions::head_ratio},
    {"RFHD", kHead, &BodyProportions::head_ratio},
    {"LBHD", kHead, &BodyProportions::head_ratio},
    {"RBHD", kHead, &BodyProportions::head_ratio},
    {"C7", kChest, &BodyProportions::trunk_ratio},
    {"T10", kChest, &BodyProportions::trunk_ratio},
    {"CLAV", kChest, &BodyProportions::trunk_ratio},
    {"STRN", kChest, &BodyProportions::trunk_ratio},
    {"RSHO", kChest, &BodyProportions::shoulder_ratio},
    {"LSHO", kChest, &BodyProportions::shoulder_ratio},
    {"RELB", kRUpperArm, &BodyProportions::arm_ratio},
    {"RWRA", kRForearm, &BodyProportions::arm_ratio},
    {"RWRB", kRForearm, &BodyProportions::arm_ratio},
    {"RFIN", kRForearm, &BodyProportions::arm_ratio},
    {"LELB", kLUpperArm, &BodyProportions::arm_ratio},
    {"LWRA", kLForearm, &BodyProportions::arm_ratio},
    {"LWRB", kLForearm, &BodyProportions::arm_ratio},
    {"LFIN", kLForearm, &BodyProportions::arm_ratio},
    {"LFWT", kPelvis, &BodyProportions::hip_ratio},
    {"RFWT", kPelvis, &BodyProportions::hip_ratio},
    {"LBWT", kPelvis, &BodyProportions::hip_ratio},
    {"RBWT", kPelvis, &BodyProportions::hip_ratio},
    {"RKNE", kRThigh, &BodyProportions::leg_ratio},
    {"RANK", kRShank, &BodyProportions::leg_ratio},
    {"RHEE", kRFoot, nullptr},
    {"RTOE", kRFoot, nullptr},
    {"RMT5", kRFoot, nullptr},
    {"LTHI", kLThigh, &BodyProportions::leg_ratio},
    {"LKNE", kLThigh, &BodyProportions::leg_ratio},
    {"LANK", kLShank, &BodyProportions::leg_ratio},
    {"LHEE", kLFoot, nullptr},
    {"LTOE", kLFoot, nullptr},
    {"LMT5", kLFoot, nullptr},
};

// Per marker (body-model order): its segment and its ratio, plus an order in which parents come first.
struct Layout {
  std::array<Segment, kBodyMarkerCount> segment;
  std::array<double BodyProportions::*, kBodyMarkerCount> ratio;
  std::array<int, kBodyMarkerCount> order;
  std::vector<int> feet;
};

const Layout& layout() {
  static const Layout kLayout = [] {
    const BodyModel& model = body_model();
    Layout l{};
    for (const MarkerRole& role : kRoles) {
      const int i = model.index_of(role.name);
      assert(i >= 0);
      l.segment[i] = role.segment;
      l.ratio[i] = role.ratio;
      if (role.segment == kRFoot || role.segment == kLFoot) l.feet.push_back(i);
    }
    for (int i = 0; i < kBodyMarkerCount; ++i) l.order[i] = i;
    std::stable_sort(l.order.begin(), l.order.end(),
                     [&](int a, int b) { return model.markers[a].level < model.markers[b].level; });
    return l;
  }();
  return kLayout;
}

// Elementary rotations, written out (cheaper than the general axis-angle formula; there are 23 per pose).
Eigen::Matrix3d rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}
Eigen::Matrix3d rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}
Eigen::Matrix3d rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

// Swing of the upper arm of the right side: elevation in a vertical plane at `plane` from the side, then the
// twist about the arm's own axis. Written as a swing about a horizontal axis so that the plane is not a
// twist: Rz(plane) Ry(-elevation) Rz(-plane) Rz(-twist).
Eigen::Matrix3d right_shoulder(double elevation, double plane, double twist) {
  return rot_z(plane) * rot_y(-elevation) * rot_z(-plane - twist);
}

// The left side is the mirror image through the YZ plane: M R M with M = diag(-1, 1, 1).
Eigen::Matrix3d mirrored(const Eigen::Matrix3d& r) {
  const Eigen::Vector3d m(-1, 1, 1);
  return m.asDiagonal() * r * m.asDiagonal();
}

}  // namespace

BodyShape body_shape(const BodyProportions& proportions) {
  const BodyModel& model = body_model();
  const Layout& l = layout();
  const Eigen::Vector3d center = model.rest_center();
  BodyShape shape;
  shape.proportions = proportions;
  for (int i = 0; i < kBodyMarkerCount; ++i) {
    const BodyMarker& m = model.markers[i];
    const Eigen::Vector3d from = m.parent == kBodyCenter ? center : model.markers[m.parent].rest;
    const double ratio = l.ratio[i] ? proportions.*(l.ratio[i]) : 1.0;
    shape.offsets[i] = (m.rest - from) * (proportions.height_scale * ratio);
    shape.limb_lengths[i] = shape.offsets[i].norm();
  }
  double lowest = model.markers[l.feet.front()].rest.z();
  for (int i : l.feet) lowest = std::min(lowest, model.markers[i].rest.z());
  shape.foot_height = lowest * proportions.height_scale;
  return shape;
}

Eigen::RowVectorXd pose_body(const BodyShape& shape, const JointAngles& a, const BodyPlacement& placement) {
  const BodyModel& model = body_model();
  const Layout& l = layout();

  std::array<Eigen::Matrix3d, kSegmentCount> r;
  r[kPelvis] = rot_z(placement.heading);
  r[kChest] = r[kPelvis] * rot_z(a[kTrunkTwist]) * rot_x(-a[kTrunkFlex]) * rot_y(a[kTrunkSide]);
  r[kHead] = r[kChest] * rot_z(a[kHeadTwist]) * rot_x(-a[kHeadFlex]) * rot_y(a[kHeadSide]);
  r[kRUpperArm] = r[kChest] * right_shoulder(a[kRShoulderElevation], a[kRShoulderPlane], a[kRShoulderTwist]);
  r[kRForearm] = r[kRUpperArm] * rot_x(a[kRElbowFlex]);
  r[kLUpperArm] =
      r[kChest] * mirrored(right_shoulder(a[kLShoulderElevation], a[kLShoulderPlane], a[kLShoulderTwist]));
  r[kLForearm] = r[kLUpperArm] * rot_x(a[kLElbowFlex]);
  r[kRThigh] = r[kPelvis] * rot_x(a[kRHipFlex]) * rot_y(-a[kRHipAbduction]);
  r[kRShank] = r[kRThigh] * rot_x(-a[kRKneeFlex]);
  r[kRFoot] = r[kRShank] * rot_x(a[kRAnkleFlex]);
  r[kLThigh] = r[kPelvis] * rot_x(a[kLHipFlex]) * rot_y(a[kLHipAbduction]);
  r[kLShank] = r[kLThigh] * rot_x(-a[kLKneeFlex]);
  r[kLFoot] = r[kLShank] * rot_x(a[kLAnkleFlex]);

  std::array<Eigen::Vector3d, kBodyMarkerCount> p;
  const Eigen::Vector3d waist(placement.x, placement.y, 0);
  for (int i : l.order) {
    const int parent = model.markers[i].parent;
    p[i] = (parent == kBodyCenter ? waist : p[parent]) + r[l.segment[i]] * shape.offsets[i];
  }
  // Feet on the floor: the waist was placed at height 0, lift everything so the lowest foot marker is at rest
  // height.
  double lowest = p[l.feet.front()].z();
  for (int i : l.feet) lowest = std::min(lowest, p[i].z());
  const double lift = shape.foot_height - lowest;

  Eigen::RowVectorXd out(3 * kBodyMarkerCount);
  for (int i = 0; i < kBodyMarkerCount; ++i) {
    out[3 * i] = p[i].x();
    out[3 * i + 1] = p[i].y();
    out[3 * i + 2] = p[i].z() + lift;
  }
  return out;
}

}  // namespace keypose
