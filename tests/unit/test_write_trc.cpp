#include "core/io/write_trc.h"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_trc.h"
#include "core/synth/synthesize_dance.h"
#include "support/test_data.h"

namespace keypose {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

Take two_marker_take() {
  Take t;
  t.fps = 60;
  t.labels = {"RFHD", "LTOE"};
  t.positions.resize(2, 6);
  t.positions << 0.1, 0.2, 1.5, -0.25, 0.125, 0.03,  //
      0.1005, 0.2, 1.5, -0.25, 0.125, 0.03;
  t.valid = ValidityRX::Ones(2, 2);
  t.valid(1, 1) = 0;
  t.subject = "Performer 1";
  return t;
}

TEST(WriteTrc, HeaderLinesFollowTheTrcLayout) {
  const std::string text = write_trc(two_marker_take());
  const auto lines = split(text, '\n');
  ASSERT_GE(lines.size(), 8u);
  EXPECT_EQ(lines[0], "PathFileType\t4\t(X/Y/Z)\tPerformer 1.trc");
  EXPECT_EQ(
      lines[1],
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames");
  EXPECT_EQ(lines[2], "60.00\t60.00\t2\t2\tmm\t60.00\t1\t2");
  EXPECT_EQ(lines[3], "Frame#\tTime\tRFHD\t\t\tLTOE\t\t");
  EXPECT_EQ(lines[4], "\t\tX1\tY1\tZ1\tX2\tY2\tZ2");
  EXPECT_EQ(lines[5], "");
  EXPECT_EQ(lines[8], "");  // the text ends with a newline
  TrcWriteOptions o;
  o.file_name = "performer-3.trc";
  EXPECT_EQ(split(write_trc(two_marker_take(), o), '\n')[0], "PathFileType\t4\t(X/Y/Z)\tperformer-3.trc");
}

TEST(WriteTrc, ValuesAreMillimetresYUpAndMissingSamplesEmpty) {
  const auto lines = split(write_trc(two_marker_take()), '\n');
  // Core (x, y, z) Z-up → TRC (x, z, -y) Y-up, in mm.
  EXPECT_EQ(lines[6], "1\t0.00000\t100.00000\t1500.00000\t-200.00000\t-250.00000\t30.00000\t-125.00000");
  EXPECT_EQ(lines[7], "2\t0.01667\t100.50000\t1500.00000\t-200.00000\t\t\t");
}

TEST(WriteTrc, ReadTrcGivesTheSynthesisedTakeBack) {
  SynthOptions o;
  o.performers = 1;
  o.cycles = 1;
  o.music = false;
  o.fps = 120;
  const Take take = synthesize_dance(o).value().performers[0];
  const std::string text = write_trc(take);
  const auto back = read_trc(ByteView(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->labels, take.labels);
  EXPECT_EQ(back->fps, 120);
  EXPECT_EQ(back->source_unit, "mm");
  ASSERT_EQ(back->frame_count(), take.frame_count());
  EXPECT_TRUE((back->valid == 1).all());
  // Five decimals of a millimetre: within 5e-9 m after the round trip through both axis mappings.
  EXPECT_LT((back->positions - take.positions).cwiseAbs().maxCoeff(), kFloatTakeM);
}

}  // namespace
}  // namespace keypose
