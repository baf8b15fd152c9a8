#include "core/body/name_rig_convention.h"

#include <algorithm>
#include <cctype>

namespace keypose {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

std::string name_rig_convention(const std::vector<std::string>& labels) {
  std::vector<std::string> names;
  for (const auto& l : labels) names.push_back(lower(l));
  auto any = [&](auto&& test) { return std::any_of(names.begin(), names.end(), test); };
  auto has = [&](const char* name) { return std::find(names.begin(), names.end(), name) != names.end(); };
  auto starts = [&](const char* prefix) {
    return any([&](const std::string& n) { return n.rfind(prefix, 0) == 0; });
  };
  // Ordered from the most telling names: a prefix, then names only one convention uses.
  if (starts("mixamorig")) return "Mixamo";
  if (starts("cc_base_")) return "Reallusion Character Creator";
  if (starts("bip01") || starts("bip001")) return "3ds Max Biped";
  if (has("lthigh") && has("rshin") && has("abdomen")) return "DAZ/Poser (CMU daz-friendly)";
  if (has("leftupperleg") && has("leftlowerleg")) return "Unity Humanoid";
  if (has("upleg_l") && has("loleg_l")) return "MakeHuman";
  if (has("thigh_l") && has("calf_l")) return "Unreal";
  if (has("upperleg_l") && has("lowerleg_l")) return "Bandai-Namco";
  if (has("chest4") || (has("chest2") && has("rightcollar"))) return "Xsens";
  if (has("pelvis") && has("lefthip") && has("leftbigtoe")) return "ZED body keypoints";
  if (has("lfemur") && has("ltibia")) return "CMU ASF";
  if (has("left_hip") && has("head_left")) return "23-joint dance skeleton";
  if (has("leftupleg") && has("leftleg")) return "CMU/Mixamo-style BVH";
  if (has("lefthip") && has("leftknee")) return "MocapBank-style BVH";
  return "";
}

}  // namespace keypose
