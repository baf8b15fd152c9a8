// The parts of an Acclaim ASF/AMC pair (see read_asf_amc.h for the format and the kinematics), read one by
// one as read_c3d reads its sections: the ASF skeleton (units, root, bone data, hierarchy), the order the
// bones are posed in, the AMC frames' values, and the joint positions those values give. read_asf_amc.cpp
// composes them. Every message starts "ASF line N: " / "AMC line N: " (or "ASF: " / "AMC: ") and says what is
// wrong.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/result.h"
#include "core/types.h"

namespace keypose::asf_amc {

constexpr std::size_t kMaxValues = std::size_t{1} << 28;  // doubles: refuse takes above 2 GiB

enum class Dof { kRx, kRy, kRz, kTx, kTy, kTz, kL };

std::optional<Dof> parse_dof(std::string_view token);  // rx, ry, rz, tx, ty, tz, l (any case)
const char* dof_name(Dof d);                           // "rx", ...

inline Error asf_error(int line, const std::string& what) {
  return make_error(ErrorCode::kMalformedFile, "ASF line " + std::to_string(line) + ": " + what);
}
inline Error amc_error(int line, const std::string& what) {
  return make_error(ErrorCode::kMalformedFile, "AMC line " + std::to_string(line) + ": " + what);
}

struct Bone {
  std::string name;
  int line = 0;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double length = 0;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // angles in the ASF angle unit
  std::string axis_order = "XYZ";
  std::vector<Dof> dofs;
  int parent = -1;  // -1: the root
  std::vector<int> children;
  int first_value = 0;  // index of its first value in a frame's value block
};

// The ASF as read: the skeleton's rest pose and the layout of an AMC frame's values (the root's, then each
// bone's in :bonedata order).
struct Skeleton {
  std::string name;
  double length_unit = 1.0;  // ":units length": lengths are in 1/length_unit inches
  bool degrees = true;
  std::vector<Dof> root_order;  // the AMC value order of the root
  std::string root_axis = "XYZ";
  Eigen::Vector3d root_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d root_orientation = Eigen::Vector3d::Zero();
  std::vector<Bone> bones;
  std::vector<int> root_children;
  std::map<std::string, int> by_name;  // bone name → index into bones
  int value_count = 0;                 // values of one AMC frame
};

// Errors: kEmptyInput (no lines), kMalformedFile (an unknown keyword, a bad number, a bone without end or
// defined twice, a hierarchy naming a bone :bonedata lacks or giving one two parents, no :bonedata or
// :hierarchy section).
Result<Skeleton> read_asf(std::string_view text);

// The bones parents first (depth first from the root, children in :hierarchy order). Errors: kMalformedFile
// naming a bone :hierarchy leaves unconnected, or a cycle.
Result<std::vector<int>> bone_order(const Skeleton& skeleton);

// The AMC frames' values, #frames by skeleton.value_count (a bone a frame leaves out keeps zeros).
struct AmcFrames {
  std::vector<double> values;
  int frames = 0;
  bool degrees = true;    // :DEGREES / :RADIANS (else the ASF's angle unit)
  int missing_bones = 0;  // bone lines frames left out (bones without dofs are not counted)
  bool gaps = false;      // frame numbers not consecutive
};

// Errors: kEmptyInput (no frames), kMalformedFile (a frame number not whole or not increasing, a line before
// the first frame, an unknown bone, the wrong number of values, a bone given twice, a bad number),
// kTooLarge.
Result<AmcFrames> read_amc_frames(std::string_view text, const Skeleton& skeleton);

// take.labels and take.parents: "root", every bone (at its proximal end), then "<bone>_end" at the tip of
// each bone without children.
void name_joints(const Skeleton& skeleton, Take& take);

// Fills take.positions (#frames by 3·#joints of name_joints, resized here) by the CMU kinematics:
// file lengths times `metres` per unit, turned from Y up to Z up. `order` is bone_order's.
void place_joints(const Skeleton& skeleton, const std::vector<int>& order, const AmcFrames& amc,
                  double metres, Take& take);

}  // namespace keypose::asf_amc
