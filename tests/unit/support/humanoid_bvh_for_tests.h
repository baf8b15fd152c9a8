// A small BVH of a standing humanoid (one frame, Y up, centimetres, facing +Z, its left at +X) whose joint
// names are chosen per rig convention: the generated headers the mapper's tests read.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace keypose::testing {

// The roles a rig's joints play, in hierarchy order (a role's parent comes before it).
struct HumanoidRole {
  const char* role;
  const char* parent;  // "" for the root
  double x, y, z;      // world position in the rest pose, cm, Y up
};

inline const std::vector<HumanoidRole>& humanoid_roles() {
  static const std::vector<HumanoidRole> kRoles = {
      {"pelvis", "", 0, 95, 0},
      {"spine", "pelvis", 0, 105, 0},
      {"chest", "spine", 0, 125, 0},
      {"neck", "chest", 0, 145, 0},
      {"head", "neck", 0, 157, 0},
      {"head_end", "head", 0, 175, 0},
      {"l_clav", "chest", 3, 140, 0},
      {"l_upperarm", "l_clav", 18, 140, 0},
      {"l_forearm", "l_upperarm", 18, 112, 0},
      {"l_hand", "l_forearm", 18, 86, 0},
      {"l_hand_end", "l_hand", 18, 76, 0},
      {"r_clav", "chest", -3, 140, 0},
      {"r_upperarm", "r_clav", -18, 140, 0},
      {"r_forearm", "r_upperarm", -18, 112, 0},
      {"r_hand", "r_forearm", -18, 86, 0},
      {"r_hand_end", "r_hand", -18, 76, 0},
      {"l_thigh", "pelvis", 9, 92, 0},
      {"l_shin", "l_thigh", 9, 50, 0},
      {"l_foot", "l_shin", 9, 8, 0},
      {"l_toe", "l_foot", 9, 2, 14},
      {"l_toe_end", "l_toe", 9, 2, 20},
      {"r_thigh", "pelvis", -9, 92, 0},
      {"r_shin", "r_thigh", -9, 50, 0},
      {"r_foot", "r_shin", -9, 8, 0},
      {"r_toe", "r_foot", -9, 2, 14},
      {"r_toe_end", "r_toe", -9, 2, 20},
  };
  return kRoles;
}

// BVH text with each role named by names[role] (a role missing from names is left out, its children hang
// from its parent; an "_end" role becomes an End Site). scale multiplies the offsets (the file's unit).
inline std::string humanoid_bvh(const std::map<std::string, std::string>& names, double scale = 1) {
  const auto& roles = humanoid_roles();
  std::map<std::string, const HumanoidRole*> by_role;
  for (const auto& r : roles) by_role[r.role] = &r;
  auto present_parent = [&](const HumanoidRole& r) {
    std::string p = r.parent;
    while (!p.empty() && !names.count(p)) p = by_role[p]->parent;
    return p;
  };
  int channels = 0;
  std::function<std::string(const HumanoidRole&, int)> block = [&](const HumanoidRole& r, int depth) {
    const std::string pad(static_cast<std::size_t>(2 * depth), ' ');
    const std::string parent = present_parent(r);
    const bool root = parent.empty();
    const bool end = std::string(r.role).size() > 4 &&
                     std::string(r.role).substr(std::string(r.role).size() - 4) == "_end";
    double px = 0, py = 0, pz = 0;
    if (!root) px = by_role[parent]->x, py = by_role[parent]->y, pz = by_role[parent]->z;
    std::string out =
        pad + (end ? "End Site" : (root ? "ROOT " : "JOINT ") + names.at(r.role)) + "\n" + pad + "{\n";
    out += pad + "  OFFSET " + std::to_string((r.x - px) * scale) + " " + std::to_string((r.y - py) * scale) +
           " " + std::to_string((r.z - pz) * scale) + "\n";
    if (!end) {
      out += pad + (root ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                         : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
      channels += root ? 6 : 3;
      for (const auto& c : roles)
        if (names.count(c.role) && present_parent(c) == r.role) out += block(c, depth + 1);
    }
    return out + pad + "}\n";
  };
  std::string text = "HIERARCHY\n";
  for (const auto& r : roles)
    if (names.count(r.role) && present_parent(r).empty()) text += block(r, 0);
  text += "MOTION\nFrames: 2\nFrame Time: 0.02\n";
  const HumanoidRole& root = roles.front();  // the pelvis, whose position channels place the body
  for (int f = 0; f < 2; ++f) {
    text += std::to_string(root.x * scale) + " " + std::to_string(root.y * scale) + " " +
            std::to_string(root.z * scale);
    for (int c = 3; c < channels; ++c) text += " 0";
    text += "\n";
  }
  return text;
}

}  // namespace keypose::testing
