#include "core/io/text.h"

#include <gtest/gtest.h>

#include <string>

namespace keypose {
namespace {

TEST(Text, TrimRemovesWhiteSpaceAndNulPaddingAtBothEndsOnly) {
  EXPECT_EQ(trim("  LFHD \t\r\n"), "LFHD");
  EXPECT_EQ(trim(std::string("RASI\0\0\0", 7)), "RASI");  // C3D pads labels with NULs
  EXPECT_EQ(trim(" a b "), "a b");
  EXPECT_EQ(trim(" \t "), "");
  EXPECT_EQ(trim(""), "");
}

TEST(Text, CaseChangesOnlyAsciiLetters) {
  EXPECT_EQ(to_lower("DataRate 120 Hz"), "datarate 120 hz");
  EXPECT_EQ(to_upper("point:labels2"), "POINT:LABELS2");
  EXPECT_EQ(to_upper("+z"), "+Z");
  EXPECT_EQ(to_lower("\xC3\x89"), "\xC3\x89");  // UTF-8 bytes kept as they are
}

TEST(Text, NumbersForPeopleHaveAtMostTwoDecimalsAndNoTrailingZeros) {
  EXPECT_EQ(number_text(25.0), "25");
  EXPECT_EQ(number_text(119.9999), "120");
  EXPECT_EQ(number_text(29.97), "29.97");
  EXPECT_EQ(number_text(65.0533447), "65.05");
  EXPECT_EQ(number_text(0.5), "0.5");
}

}  // namespace
}  // namespace keypose
