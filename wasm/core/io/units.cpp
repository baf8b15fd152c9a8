#include "core/io/units.h"

#include <string>

#include "core/io/text.h"
#include "core/io/tokenize_lines.h"

namespace keypose {

namespace {

constexpr double kMetresPerInch = 0.0254;  // exact, by definition

struct Spelling {
  const char* spelling;
  LengthUnit unit;
};

constexpr Spelling kUnits[] = {
    {"mm", {"mm", 0.001}},
    {"millimetre", {"mm", 0.001}},
    {"millimetres", {"mm", 0.001}},
    {"millimeter", {"mm", 0.001}},
    {"millimeters", {"mm", 0.001}},
    {"cm", {"cm", 0.01}},
    {"centimetre", {"cm", 0.01}},
    {"centimetres", {"cm", 0.01}},
    {"centimeter", {"cm", 0.01}},
    {"centimeters", {"cm", 0.01}},
    {"dm", {"dm", 0.1}},
    {"decimetre", {"dm", 0.1}},
    {"decimetres", {"dm", 0.1}},
    {"decimeter", {"dm", 0.1}},
    {"decimeters", {"dm", 0.1}},
    {"m", {"m", 1.0}},
    {"metre", {"m", 1.0}},
    {"metres", {"m", 1.0}},
    {"meter", {"m", 1.0}},
    {"meters", {"m", 1.0}},
    {"in", {"in", kMetresPerInch}},
    {"inch", {"in", kMetresPerInch}},
    {"inches", {"in", kMetresPerInch}},
};

}  // namespace

std::optional<LengthUnit> find_length_unit(std::string_view spelling) {
  const std::string_view given = trim(spelling);
  const std::string key = to_lower(given);
  for (const Spelling& s : kUnits)
    if (key == s.spelling) return s.unit;
  // in/K: 1/K inch.
  if (key.rfind("in/", 0) == 0) {
    double k = 0;
    if (parse_finite_double(std::string_view(key).substr(3), k) && k > 0)
      return LengthUnit{given, kMetresPerInch / k};
  }
  return std::nullopt;
}

}  // namespace keypose
