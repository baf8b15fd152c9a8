#include "core/io/c3d_sections.h"
#include "core/io/text.h"
#include "core/io/units.h"

namespace keypose::c3d {

PointSpace point_space(const Parameters& params, std::vector<std::string>& warnings) {
  PointSpace space;
  if (auto u = params.text("POINT:UNITS")) {
    if (const auto unit = find_length_unit(*u))
      space.unit = std::string(unit->name), space.metres = unit->metres;
    else
      warnings.push_back("C3D: POINT:UNITS is '" + *u + "', not a known length unit; assumed mm");
  } else {
    warnings.push_back("C3D: POINT:UNITS is missing; assumed mm");
  }

  if (auto ys = params.text("POINT:Y_SCREEN")) {
    const std::string s = to_upper(*ys);
    if (s.size() == 2 && (s[0] == '+' || s[0] == '-') && (s[1] == 'X' || s[1] == 'Y' || s[1] == 'Z')) {
      space.up = to_lower(s.substr(1))[0];
      space.up_negative = s[0] == '-';
    } else {
      warnings.push_back("C3D: POINT:Y_SCREEN is '" + *ys + "', not an axis; assumed +Z up");
    }
  }
  if (space.up_negative)
    warnings.push_back(std::string("C3D: POINT:Y_SCREEN is -") + space.up +
                       ": the file is upside down; rotated so that Z is up");
  return space;
}

}  // namespace keypose::c3d
