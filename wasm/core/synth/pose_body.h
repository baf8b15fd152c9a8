// Joint angles and body proportions → the 33 marker positions of the body model (forward kinematics along the
// body model's parent links, so every link keeps the length of the performer's body in every pose).
#pragma once

#include <array>

#include <Eigen/Core>

#include "core/body/body_model.h"

namespace keypose {

// Joint angles in radians. Axes of the body model: X the performer's right, Y the front, Z up.
// Arm and leg angles are anatomical (the left side is the mirror image of the right: the same values make a
// symmetric pose). All zero is the rest pose of shared/body-model.json (standing, arms hanging).
enum JointAngle {
  kTrunkFlex,           // forward bend at the waist (+ forwards)
  kTrunkSide,           // lateral lean (+ towards the performer's right)
  kTrunkTwist,          // rotation about the vertical (+ turns the chest to the left)
  kHeadFlex,            // nod (+ looks down)
  kHeadSide,            // tilt (+ towards the right)
  kHeadTwist,           // turn (+ looks left)
  kRShoulderElevation,  // angle of the upper arm from hanging down
  kRShoulderPlane,      // plane of elevation: 0 sideways (abduction), +90° forwards (flexion), <0 behind
  kRShoulderTwist,      // external rotation about the upper arm's axis
  kRElbowFlex,
  kLShoulderElevation,
  kLShoulderPlane,
  kLShoulderTwist,
  kLElbowFlex,
  kRHipFlex,       // thigh forwards
  kRHipAbduction,  // thigh outwards
  kRKneeFlex,
  kRAnkleFlex,  // dorsiflexion (+ toes up)
  kLHipFlex,
  kLHipAbduction,
  kLKneeFlex,
  kLAnkleFlex,
  kJointAngleCount
};

using JointAngles = std::array<double, kJointAngleCount>;

// A performer's build, as ratios to the body model's rest pose.
struct BodyProportions {
  double height_scale = 1;    // every link (0.9–1.1 in the demo)
  double trunk_ratio = 1;     // waist → chest → neck links
  double shoulder_ratio = 1;  // neck → shoulder links (shoulder width)
  double arm_ratio = 1;       // upper arm and forearm/hand links
  double leg_ratio = 1;       // thigh and shank links
  double hip_ratio = 1;       // waist centre → waist marker links (hip width)
  double head_ratio = 1;      // neck → head marker links
};

// The performer's rest pose as offsets along the links.
struct BodyShape {
  BodyProportions proportions;
  std::array<Eigen::Vector3d, kBodyMarkerCount>
      offsets;  // marker minus parent (or minus the waist centre), metres
  std::array<double, kBodyMarkerCount> limb_lengths;  // |offsets|: what pose_body preserves
  double foot_height = 0;  // rest height of the lowest foot marker above the floor, metres
};

BodyShape body_shape(const BodyProportions& proportions);

// Where the body stands: the waist centre's floor position and the heading (the direction of the body's
// front, Y, in global coordinates is (-sin heading, cos heading, 0)).
struct BodyPlacement {
  double x = 0;
  double y = 0;
  double heading = 0;  // radians about Z
};

// The head turns about each head marker's own parent (CLAV for the front, C7 for the back markers) so that
// the links keep their lengths; the head is therefore not exactly rigid (about 2 cm between front and back
// markers at a 20° nod), which no link-based stage sees. Marker positions: 1 by 3·33 (x, y, z per marker in
// body-model order), metres, Z up. The waist height follows from the pose: the lowest foot marker rests at
// the rest pose's foot height (the feet stay on the floor).
Eigen::RowVectorXd pose_body(const BodyShape& shape, const JointAngles& angles,
                             const BodyPlacement& placement);

}  // namespace keypose
