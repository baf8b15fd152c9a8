#include "core/io/units.h"

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(Units, ShortNamesAndSpelledOutFormsGiveMetresAndTheCanonicalName) {
  const std::pair<const char*, std::pair<const char*, double>> cases[] = {
      {"mm", {"mm", 0.001}},  {"Millimetres", {"mm", 0.001}}, {"MILLIMETERS", {"mm", 0.001}},
      {"cm", {"cm", 0.01}},   {"centimeter", {"cm", 0.01}},   {"DM", {"dm", 0.1}},
      {" m ", {"m", 1.0}},    {"metres", {"m", 1.0}},         {"Meters", {"m", 1.0}},
      {"in", {"in", 0.0254}}, {"INCH", {"in", 0.0254}},       {"inches", {"in", 0.0254}},
  };
  for (const auto& [spelling, expected] : cases) {
    const auto unit = find_length_unit(spelling);
    ASSERT_TRUE(unit.has_value()) << spelling;
    EXPECT_EQ(unit->name, expected.first) << spelling;
    EXPECT_DOUBLE_EQ(unit->metres, expected.second) << spelling;
  }
}

TEST(Units, AFractionOfAnInchIsTheAcclaimUnit) {
  const auto cmu = find_length_unit("in/0.45");
  ASSERT_TRUE(cmu.has_value());
  EXPECT_EQ(cmu->name, "in/0.45");
  EXPECT_DOUBLE_EQ(cmu->metres, 0.0254 / 0.45);
  EXPECT_FALSE(find_length_unit("in/0").has_value());
  EXPECT_FALSE(find_length_unit("in/-2").has_value());
  EXPECT_FALSE(find_length_unit("in/x").has_value());
}

TEST(Units, UnknownOrEmptyNamesAreNotUnits) {
  for (const char* s : {"", "  ", "km", "feet", "mmm", "m2", "furlong"})
    EXPECT_FALSE(find_length_unit(s).has_value()) << s;
}

}  // namespace
}  // namespace keypose
