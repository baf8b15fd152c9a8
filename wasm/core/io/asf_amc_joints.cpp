// The joints of an ASF skeleton and their positions in every AMC frame (the CMU kinematics of read_asf_amc.h;
// take.source_up_axis is the file's, Y).
#include <cctype>

#include <Eigen/Geometry>

#include "core/io/asf_amc_sections.h"
#include "core/io/rotation_to_z_up.h"

namespace keypose::asf_amc {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Rotation of angles (x, y, z) applied in `order` (first innermost), column vectors.
Eigen::Matrix3d ordered_rotation(const Eigen::Vector3d& angles_rad, const std::string& order) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (char c : order) {
    const int k = std::toupper(static_cast<unsigned char>(c)) - 'X';
    r = Eigen::AngleAxisd(angles_rad[k], Eigen::Vector3d::Unit(k)).toRotationMatrix() * r;
  }
  return r;
}

// The rest pose's per-bone axes C (and C⁻¹) and unit directions, and the root's C.
struct RestFrames {
  std::vector<Eigen::Matrix3d> c, c_inverse;
  std::vector<Eigen::Vector3d> direction;
  Eigen::Matrix3d c_root;
};

RestFrames rest_frames(const Skeleton& asf) {
  const double asf_angle = asf.degrees ? kPi / 180.0 : 1.0;
  RestFrames rest;
  rest.c.resize(asf.bones.size());
  rest.c_inverse.resize(asf.bones.size());
  rest.direction.resize(asf.bones.size());
  for (std::size_t b = 0; b < asf.bones.size(); ++b) {
    rest.c[b] = ordered_rotation(asf.bones[b].axis * asf_angle, asf.bones[b].axis_order);
    rest.c_inverse[b] = rest.c[b].transpose();
    rest.direction[b] = asf.bones[b].direction;
    const double n = rest.direction[b].norm();
    if (n > 0) rest.direction[b] /= n;  // unit direction: `length` carries the size
  }
  rest.c_root = ordered_rotation(asf.root_orientation * asf_angle, asf.root_axis);
  return rest;
}

struct RootPose {
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
};

// The root's values of one frame: AMC translations are absolute (they replace :root position).
RootPose root_pose(const Skeleton& asf, const RestFrames& rest, const double* row, double angle) {
  Eigen::Vector3d position = asf.root_position, angles = Eigen::Vector3d::Zero();
  bool translated = false;
  for (std::size_t k = 0; k < asf.root_order.size(); ++k) {
    const Dof d = asf.root_order[k];
    if (d == Dof::kTx || d == Dof::kTy || d == Dof::kTz) {
      if (!translated) position.setZero();
      translated = true;
      position[static_cast<int>(d) - static_cast<int>(Dof::kTx)] = row[k];
    } else {
      angles[static_cast<int>(d)] = row[k] * angle;
    }
  }
  return {position, rest.c_root * ordered_rotation(angles, asf.root_axis) * rest.c_root.transpose()};
}

// A bone's motion in one frame: M from its rotation values (the first innermost), its translation and the
// length it stretches to.
struct BoneMotion {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double length = 0;
};

BoneMotion bone_motion(const Bone& bone, const double* row, double angle) {
  BoneMotion out;
  out.length = bone.length;
  for (std::size_t k = 0; k < bone.dofs.size(); ++k) {
    const double v = row[bone.first_value + k];
    switch (bone.dofs[k]) {
      case Dof::kRx:
      case Dof::kRy:
      case Dof::kRz: {
        const int axis = static_cast<int>(bone.dofs[k]);
        out.m = Eigen::AngleAxisd(v * angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix() * out.m;
        break;
      }
      case Dof::kL:
        out.length += v;
        break;
      default:
        out.translation[static_cast<int>(bone.dofs[k]) - static_cast<int>(Dof::kTx)] = v;
        break;
    }
  }
  return out;
}

}  // namespace

void name_joints(const Skeleton& asf, Take& take) {
  take.labels.push_back("root");
  take.parents.push_back(-1);
  for (const Bone& b : asf.bones) take.labels.push_back(b.name), take.parents.push_back(1 + b.parent);
  for (std::size_t b = 0; b < asf.bones.size(); ++b)
    if (asf.bones[b].children.empty()) {
      take.labels.push_back(asf.bones[b].name + "_end");
      take.parents.push_back(1 + static_cast<int>(b));
    }
}

void place_joints(const Skeleton& asf, const std::vector<int>& order, const AmcFrames& amc, double metres,
                  Take& take) {
  std::vector<int> leaves;
  for (std::size_t b = 0; b < asf.bones.size(); ++b)
    if (asf.bones[b].children.empty()) leaves.push_back(static_cast<int>(b));
  const Eigen::Index joints = 1 + static_cast<Eigen::Index>(asf.bones.size() + leaves.size());
  take.positions.resize(amc.frames, 3 * joints);

  const double angle = amc.degrees ? kPi / 180.0 : 1.0;
  const Eigen::Matrix3d to_z_up = rotation_to_z_up(take.source_up_axis);
  const RestFrames rest = rest_frames(asf);
  std::vector<Eigen::Matrix3d> rotation(asf.bones.size());
  std::vector<Eigen::Vector3d> tip(asf.bones.size());
  auto store = [&](Eigen::Index frame, Eigen::Index joint, const Eigen::Vector3d& p) {
    take.positions.block<1, 3>(frame, 3 * joint) = (to_z_up * p * metres).transpose().cast<float>();
  };
  for (int f = 0; f < amc.frames; ++f) {
    const double* row = amc.values.data() + static_cast<std::size_t>(f) * asf.value_count;
    const RootPose root = root_pose(asf, rest, row, angle);
    store(f, 0, root.position);
    for (int b : order) {
      const Bone& bone = asf.bones[b];
      const BoneMotion motion = bone_motion(bone, row, angle);
      const Eigen::Matrix3d& parent_rotation = bone.parent < 0 ? root.rotation : rotation[bone.parent];
      const Eigen::Vector3d& start = bone.parent < 0 ? root.position : tip[bone.parent];
      rotation[b] = parent_rotation * rest.c[b] * motion.m * rest.c_inverse[b];
      tip[b] = start + rotation[b] * (rest.direction[b] * motion.length + rest.c[b] * motion.translation);
      store(f, 1 + b, start);
    }
    for (std::size_t k = 0; k < leaves.size(); ++k)
      store(f, 1 + static_cast<Eigen::Index>(asf.bones.size() + k), tip[leaves[k]]);
  }
}

}  // namespace keypose::asf_amc
