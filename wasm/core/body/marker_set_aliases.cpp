#include "core/body/marker_set_aliases.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "core/body/body_model.h"

namespace keypose {

namespace {

struct Alias {
  const char* body;
  const char* set;
};

const std::map<std::string, Alias>& aliases() {
  static const std::map<std::string, Alias> kAliases = [] {
    std::map<std::string, Alias> a;
    auto sided = [&](const std::string& left_name, const std::string& right_name, const char* left_body,
                     const char* right_body, const char* set) {
      a[left_name] = {left_body, set};
      a[right_name] = {right_body, set};
    };
    const char* pig = "Plug-in Gait";
    sided("LASI", "RASI", "LFWT", "RFWT", pig);
    sided("LPSI", "RPSI", "LBWT", "RBWT", pig);
    const char* isb = "ISB/CAST";
    sided("L_IAS", "R_IAS", "LFWT", "RFWT", isb);
    sided("L_IPS", "R_IPS", "LBWT", "RBWT", isb);
    sided("L_SAE", "R_SAE", "LSHO", "RSHO", isb);
    sided("L_HLE", "R_HLE", "LELB", "RELB", isb);
    sided("L_RSP", "R_RSP", "LWRA", "RWRA", isb);
    sided("L_USP", "R_USP", "LWRB", "RWRB", isb);
    sided("L_UHE", "R_UHE", "LWRB", "RWRB", isb);  // the ulnar head, beside the styloid
    sided("L_HM2", "R_HM2", "LFIN", "RFIN", isb);
    sided("L_FLE", "R_FLE", "LKNE", "RKNE", isb);
    sided("L_FAL", "R_FAL", "LANK", "RANK", isb);
    sided("L_FCC", "R_FCC", "LHEE", "RHEE", isb);
    sided("L_FM2", "R_FM2", "LTOE", "RTOE", isb);
    sided("L_FM5", "R_FM5", "LMT5", "RMT5", isb);
    sided("L_HF", "R_HF", "LFHD", "RFHD", isb);
    sided("L_HB", "R_HB", "LBHD", "RBHD", isb);
    a["CV7"] = {"C7", isb};
    a["TV10"] = {"T10", isb};
    a["SJN"] = {"CLAV", isb};
    a["SXS"] = {"STRN", isb};
    const char* opti = "OptiTrack";
    sided("WAISTLFRONT", "WAISTRFRONT", "LFWT", "RFWT", opti);
    sided("WAISTLBACK", "WAISTRBACK", "LBWT", "RBWT", opti);
    sided("LSHOULDERTOP", "RSHOULDERTOP", "LSHO", "RSHO", opti);
    sided("LELBOWOUT", "RELBOWOUT", "LELB", "RELB", opti);
    sided("LWRISTIN", "RWRISTIN", "LWRA", "RWRA", opti);
    sided("LWRISTOUT", "RWRISTOUT", "LWRB", "RWRB", opti);
    sided("LHANDOUT", "RHANDOUT", "LFIN", "RFIN", opti);
    a["LTHIGH"] = {"LTHI", opti};  // the body model has one thigh marker, on the left
    sided("LKNEEOUT", "RKNEEOUT", "LKNE", "RKNE", opti);
    sided("LANKLEOUT", "RANKLEOUT", "LANK", "RANK", opti);
    sided("LHEEL", "RHEEL", "LHEE", "RHEE", opti);
    sided("LTOEIN", "RTOEIN", "LTOE", "RTOE", opti);
    sided("LTOEOUT", "RTOEOUT", "LMT5", "RMT5", opti);
    // OptiTrack Biomech (57): the ISB landmarks written without the underscore.
    const char* biomech = "OptiTrack Biomech";
    sided("LIAS", "RIAS", "LFWT", "RFWT", biomech);
    sided("LIPS", "RIPS", "LBWT", "RBWT", biomech);
    sided("LCAJ", "RCAJ", "LSHO", "RSHO", biomech);
    sided("LHLE", "RHLE", "LELB", "RELB", biomech);
    sided("LRSP", "RRSP", "LWRA", "RWRA", biomech);
    sided("LUSP", "RUSP", "LWRB", "RWRB", biomech);
    sided("LHM2", "RHM2", "LFIN", "RFIN", biomech);
    sided("LFLE", "RFLE", "LKNE", "RKNE", biomech);
    sided("LFAL", "RFAL", "LANK", "RANK", biomech);
    sided("LFCC", "RFCC", "LHEE", "RHEE", biomech);
    sided("LFM2", "RFM2", "LTOE", "RTOE", biomech);
    sided("LFM5", "RFM5", "LMT5", "RMT5", biomech);
    sided("LAH", "RAH", "LFHD", "RFHD", biomech);
    sided("LPH", "RPH", "LBHD", "RBHD", biomech);
    a["BACKTOP"] = {"C7", opti};
    a["CHEST"] = {"CLAV", opti};
    return a;
  }();
  return kAliases;
}

}  // namespace

std::string marker_base_name(const std::string& label) {
  const auto colon = label.find_last_of(':');
  std::string name = colon == std::string::npos ? label : label.substr(colon + 1);
  const auto first = name.find_first_not_of(" \t");
  const auto last = name.find_last_not_of(" \t");
  name = first == std::string::npos ? "" : name.substr(first, last - first + 1);
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::toupper(c); });
  if (name.rfind("SKELETON", 0) == 0)
    if (const auto cut = name.find('_'); cut != std::string::npos) name = name.substr(cut + 1);
  return name;
}

std::string body_marker_alias(const std::string& base_name, std::string* set) {
  if (set) set->clear();
  if (body_model().index_of(base_name) >= 0) return base_name;
  const auto it = aliases().find(base_name);
  if (it == aliases().end()) return "";
  if (set) *set = it->second.set;
  return it->second.body;
}

}  // namespace keypose
