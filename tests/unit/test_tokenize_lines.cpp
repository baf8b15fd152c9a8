#include "core/io/tokenize_lines.h"

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(TokenizeLines, NumbersLinesAndSkipsEmptyAndCommentLines) {
  const auto lines = tokenize_lines("HIERARCHY\n\n  ROOT\tHips \r\n# note\nOFFSET 1 2 3", '#');
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].number, 1);
  EXPECT_EQ(lines[1].number, 3);
  ASSERT_EQ(lines[1].tokens.size(), 2u);
  EXPECT_EQ(lines[1].tokens[1], "Hips");  // the CR of a CRLF line end is whitespace
  EXPECT_EQ(lines[2].number, 5);
  EXPECT_EQ(lines[2].tokens.size(), 4u);
}

TEST(TokenizeLines, WithoutACommentCharacterHashIsAToken) {
  const auto lines = tokenize_lines("# 1\n");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].tokens[0], "#");
  EXPECT_TRUE(tokenize_lines("").empty());
}

}  // namespace
}  // namespace keypose

namespace keypose {
namespace {

TEST(ParseFiniteDouble, TakesWholeFiniteNumbersOnly) {
  double v = 0;
  EXPECT_TRUE(parse_finite_double("-12.5e-1", v));
  EXPECT_DOUBLE_EQ(v, -1.25);
  EXPECT_FALSE(parse_finite_double("1.0x", v));
  EXPECT_FALSE(parse_finite_double("nan", v));
  EXPECT_FALSE(parse_finite_double("inf", v));
  EXPECT_FALSE(parse_finite_double("", v));
  EXPECT_FALSE(parse_finite_double(std::string(80, '1'), v));
}

}  // namespace
}  // namespace keypose
