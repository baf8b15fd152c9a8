// The naming convention a rig's joint names follow, said the way its users know it ("Mixamo", "Unity
// Humanoid", "DAZ/Poser", ...), from telltale names: told to the user, never used to map.
#pragma once

#include <string>
#include <vector>

namespace keypose {

// "" when none of the known conventions' telltales is among the labels.
std::string name_rig_convention(const std::vector<std::string>& labels);

}  // namespace keypose
