#include "core/io/write_csv.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/body_model.h"

namespace keypose {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == sep)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

BodyMotion two_frames() {
  BodyMotion m;
  m.fps = 50;
  m.positions = MatrixRXf::Zero(2, 3 * kBodyMarkerCount);
  for (int c = 0; c < 3 * kBodyMarkerCount; ++c) m.positions(1, c) = 0.001f * c;
  m.positions(0, 5) = -1.25f;  // RFHD z in frame 0
  m.positions(1, 3 * kBodyMarkerCount - 1) = NAN;
  return m;
}

TEST(WriteCsv, HeaderNamesEveryBodyMarkerInModelOrder) {
  const auto lines = split(write_csv(two_frames()), '\n');
  ASSERT_EQ(lines.size(), 4u);  // header, two frames, the empty rest after the final newline
  EXPECT_EQ(lines[3], "");
  const auto header = split(lines[0], ',');
  ASSERT_EQ(header.size(), 2u + 3 * kBodyMarkerCount);
  EXPECT_EQ(header[0], "frame");
  EXPECT_EQ(header[1], "time");
  EXPECT_EQ(header[2], body_model().markers[0].name + "_x");
  EXPECT_EQ(header[6], "RFHD_y");
  EXPECT_EQ(header.back(), body_model().markers.back().name + "_z");
}

TEST(WriteCsv, RowsHoldFrameTimeAndMetres) {
  const auto lines = split(write_csv(two_frames()), '\n');
  const auto f0 = split(lines[1], ',');
  const auto f1 = split(lines[2], ',');
  ASSERT_EQ(f0.size(), 2u + 3 * kBodyMarkerCount);
  ASSERT_EQ(f1.size(), f0.size());
  EXPECT_EQ(f0[0], "0");
  EXPECT_EQ(f1[0], "1");
  EXPECT_EQ(f1[1], "0.020000");  // 1 / 50 fps
  EXPECT_EQ(f0[2 + 5], "-1.250000");
  EXPECT_EQ(f1[2 + 40], "0.040000");
  EXPECT_EQ(f1.back(), "");  // not finite: an empty field
  CsvWriteOptions o;
  o.decimals = 2;
  EXPECT_EQ(split(split(write_csv(two_frames(), o), '\n')[2], ',')[2 + 40], "0.04");
}

}  // namespace
}  // namespace keypose
