#include "core/io/read_trc.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_data.h"

namespace keypose {
namespace {

ByteView view(const std::string& s) {
  return ByteView(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
}

bool has_warning(const Take& t, const std::string& part) {
  for (const auto& w : t.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

// A two-marker TRC in the layout that Motion Analysis and OpenSim write (header on lines 1-3).
std::string small_trc(const std::string& units, const std::vector<std::string>& rows, int frames = 2,
                      const std::string& extra_header_name = "", const std::string& extra_header_value = "") {
  std::string s = "PathFileType\t4\t(X/Y/Z)\twalk.trc\n";
  s += "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames" +
       (extra_header_name.empty() ? "" : "\t" + extra_header_name) + "\n";
  s += "60\t60\t" + std::to_string(frames) + "\t2\t" + units + "\t60\t1\t" + std::to_string(frames) +
       (extra_header_value.empty() ? "" : "\t" + extra_header_value) + "\n";
  s += "Frame#\tTime\tLASI\t\t\tRASI\t\t\n";
  s += "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n";
  s += "\n";
  for (const auto& r : rows) s += r + "\n";
  return s;
}

TEST(ReadTrc, SmallFileInMillimetresYUpBecomesMetresZUp) {
  const std::string text =
      small_trc("mm", {"1\t0.000\t10\t1000\t-20\t30\t900\t40", "2\t0.01667\t11\t1001\t-21\t31\t901\t41"});
  auto r = read_trc(view(text));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Take& t = *r;
  EXPECT_EQ(t.format, "trc");
  EXPECT_EQ(t.frame_count(), 2);
  EXPECT_EQ(t.marker_count(), 2);
  EXPECT_EQ(t.labels, (std::vector<std::string>{"LASI", "RASI"}));
  EXPECT_DOUBLE_EQ(t.fps, 60.0);
  EXPECT_EQ(t.source_unit, "mm");
  EXPECT_EQ(t.source_up_axis, 'y');
  EXPECT_TRUE(t.subject.empty());
  // (x, y, z)_Yup = (10, 1000, -20) mm -> (x, -z, y) = (0.010, 0.020, 1.000) m.
  EXPECT_NEAR(t.positions(0, 0), 0.010, kFloatTakeM);
  EXPECT_NEAR(t.positions(0, 1), 0.020, kFloatTakeM);
  EXPECT_NEAR(t.positions(0, 2), 1.000, 1e-12);
  EXPECT_NEAR(t.positions(1, 3), 0.031, kFloatTakeM);
  EXPECT_NEAR(t.positions(1, 4), -0.041, kFloatTakeM);
  EXPECT_NEAR(t.positions(1, 5), 0.901, kFloatTakeM);
  EXPECT_TRUE((t.valid == 1).all());
  EXPECT_TRUE(t.warnings.empty());
}

TEST(ReadTrc, UnitsCentimetresAndMetres) {
  auto cm = read_trc(view(small_trc("cm", {"1\t0\t1\t2\t3\t4\t5\t6", "2\t0.1\t1\t2\t3\t4\t5\t6"})));
  ASSERT_TRUE(cm.ok());
  EXPECT_EQ(cm->source_unit, "cm");
  EXPECT_NEAR(cm->positions(0, 2), 0.02, kFloatTakeM);
  auto m = read_trc(view(small_trc("m", {"1\t0\t1\t2\t3\t4\t5\t6", "2\t0.1\t1\t2\t3\t4\t5\t6"})));
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->source_unit, "m");
  EXPECT_NEAR(m->positions(0, 2), 2.0, 1e-12);
  EXPECT_NEAR(m->positions(0, 1), -3.0, 1e-12);
}

TEST(ReadTrc, UpAxisOptionAndHeaderColumn) {
  const std::vector<std::string> rows = {"1\t0\t1\t2\t3\t4\t5\t6", "2\t0.1\t1\t2\t3\t4\t5\t6"};
  TrcOptions z_up;
  z_up.up_axis = 'z';
  auto r = read_trc(view(small_trc("m", rows)), z_up);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->source_up_axis, 'z');
  EXPECT_NEAR(r->positions(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(r->positions(0, 1), 2.0, 1e-12);
  EXPECT_NEAR(r->positions(0, 2), 3.0, 1e-12);
  auto x = read_trc(view(small_trc("m", rows, 2, "UpAxis", "X")));
  ASSERT_TRUE(x.ok());
  EXPECT_EQ(x->source_up_axis, 'x');
  EXPECT_NEAR(x->positions(0, 0), -3.0, 1e-12);  // -90° about Y: (x, y, z) -> (-z, y, x)
  EXPECT_NEAR(x->positions(0, 1), 2.0, 1e-12);
  EXPECT_NEAR(x->positions(0, 2), 1.0, 1e-12);
}

TEST(ReadTrc, EmptyFieldsAndNanAreInvalidSamplesAtZero) {
  const std::string text = small_trc(
      "mm", {"1\t0\t\t\t\t4\t5\t6", "2\t0.1\t1\tNaN\t3\t4\t5\t6", "3\t0.2\t1\t2\t3\tnan\tnan\tnan"}, 3);
  auto r = read_trc(view(text));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->valid(0, 0), 0);
  EXPECT_EQ(r->valid(0, 1), 1);
  EXPECT_EQ(r->valid(1, 0), 0);
  EXPECT_EQ(r->valid(2, 0), 1);
  EXPECT_EQ(r->valid(2, 1), 0);
  EXPECT_EQ((r->valid == 0).count(), 3);
  EXPECT_FALSE(r->positions.array().isNaN().any());
  EXPECT_EQ(r->positions(1, 0), 0.0);
  EXPECT_EQ(r->positions(1, 2), 0.0);
  EXPECT_NEAR(r->positions(2, 2), 0.002, kFloatTakeM);
}

TEST(ReadTrc, WrongValueCountNamesTheLine) {
  // Line 7 is the first data row (line 6 is the blank line after X1 Y1 Z1); line 8 lacks a value.
  const std::string text = small_trc("mm", {"1\t0\t1\t2\t3\t4\t5\t6", "2\t0.1\t1\t2\t3\t4\t5"});
  auto r = read_trc(view(text));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kMalformedFile);
  EXPECT_EQ(r.error().message, "TRC line 8: expected 6 values, found 5");
  auto extra = read_trc(view(small_trc("mm", {"1\t0\t1\t2\t3\t4\t5\t6\t7"})));
  ASSERT_FALSE(extra.ok());
  EXPECT_EQ(extra.error().message, "TRC line 7: expected 6 values, found 7");
}

TEST(ReadTrc, BadNumberNamesLineMarkerAndAxis) {
  auto r = read_trc(view(small_trc("mm", {"1\t0\t1\t2\t3\t4\t5\t6", "2\t0.1\t1\t2\t3\t4\t5x\t6"})));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kMalformedFile);
  EXPECT_EQ(r.error().message.rfind("TRC line 8: '5x' is not a number", 0), 0u) << r.error().message;
  EXPECT_NE(r.error().message.find("RASI Y"), std::string::npos) << r.error().message;
  auto t = read_trc(view(small_trc("mm", {"1\tsoon\t1\t2\t3\t4\t5\t6"})));
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message, "TRC line 7: time 'soon' is not a number");
}

TEST(ReadTrc, EmptyAndForeignInputs) {
  auto e = read_trc(view(""));
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().code, ErrorCode::kEmptyInput);
  auto ws = read_trc(view(" \r\n\n"));
  ASSERT_FALSE(ws.ok());
  EXPECT_EQ(ws.error().code, ErrorCode::kEmptyInput);
  auto nul = read_trc(ByteView{});
  ASSERT_FALSE(nul.ok());
  EXPECT_EQ(nul.error().code, ErrorCode::kEmptyInput);
  auto bvh = read_trc(view("HIERARCHY\nROOT Hips\n"));
  ASSERT_FALSE(bvh.ok());
  EXPECT_EQ(bvh.error().code, ErrorCode::kUnsupportedFormat);
  auto header_only = read_trc(view("PathFileType\t4\t(X/Y/Z)\tx.trc\n"));
  ASSERT_FALSE(header_only.ok());
  EXPECT_EQ(header_only.error().code, ErrorCode::kMalformedFile);
  EXPECT_EQ(header_only.error().message.rfind("TRC line 2: ", 0), 0u) << header_only.error().message;
  auto no_frames = read_trc(view(small_trc("mm", {}, 0)));
  ASSERT_FALSE(no_frames.ok());
  EXPECT_EQ(no_frames.error().code, ErrorCode::kEmptyInput);
}

TEST(ReadTrc, CountsThatDisagreeWithTheHeaderWarn) {
  auto r = read_trc(view(small_trc("mm", {"1\t0\t1\t2\t3\t4\t5\t6"}, 5)));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->frame_count(), 1);
  EXPECT_TRUE(has_warning(*r, "NumFrames is 5 but the file holds 1 frames"));
  // CRLF line ends and trailing tabs (as FiLMBOX writes) change nothing.
  std::string crlf = small_trc("mm", {"1\t0\t1\t2\t3\t4\t5\t6\t", "2\t0.1\t1\t2\t3\t4\t5\t6 "});
  std::string out;
  for (char c : crlf) out += c == '\n' ? std::string("\r\n") : std::string(1, c);
  auto c = read_trc(view(out));
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->frame_count(), 2);
  EXPECT_NEAR(c->positions(1, 5), 0.005, kFloatTakeM);
}

TEST(ReadTrc, LooksLikeTrc) {
  EXPECT_TRUE(looks_like_trc(view("PathFileType\t4\t(X/Y/Z)\tx.trc\n")));
  EXPECT_TRUE(looks_like_trc(view("\xEF\xBB\xBFPathFileType\t4\n")));
  EXPECT_FALSE(looks_like_trc(view("HIERARCHY\n")));
  EXPECT_FALSE(looks_like_trc(view("")));
}

// The MOTEK sample (FiLMBOX export, Y up, mm, 30 fps). Expected values read from the text by hand.
TEST(ReadTrcConformance, BalletReducedHas100FramesOf41Markers) {
  KEYPOSE_REQUIRE_FILE(path, "conformance/ballet_reduced.trc");
  auto r = read_trc(::keypose::testing::read_bytes(path));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Take& t = *r;
  EXPECT_EQ(t.frame_count(), 100);
  EXPECT_EQ(t.marker_count(), 41);
  EXPECT_DOUBLE_EQ(t.fps, 30.0);
  EXPECT_EQ(t.source_unit, "mm");
  EXPECT_EQ(t.labels[0], "RFHD");
  EXPECT_EQ(t.labels[1], "LBHD");
  EXPECT_EQ(t.labels[40], "LFHD");
  EXPECT_TRUE((t.valid == 1).all());
  EXPECT_TRUE(t.warnings.empty());
  // Frame 1, RFHD: 93.08053 1542.35255 -121.98482 (Y up) -> (0.09308053, 0.12198482, 1.54235255) Z up.
  EXPECT_NEAR(t.positions(0, 0), 0.09308053, kFloatTakeM);
  EXPECT_NEAR(t.positions(0, 1), 0.12198482, kFloatTakeM);
  EXPECT_NEAR(t.positions(0, 2), 1.54235255, kFloatTakeM);
  // Frame 100, RFHD: -68.85837 1595.47900 -80.09546.
  EXPECT_NEAR(t.positions(99, 0), -0.06885837, 1e-9);
  EXPECT_NEAR(t.positions(99, 1), 0.08009546, kFloatTakeM);
  EXPECT_NEAR(t.positions(99, 2), 1.59547900, kFloatTakeM);
}

TEST(ReadTrcConformance, TPoseHas89FramesAndHeadAboveFeet) {
  KEYPOSE_REQUIRE_FILE(path, "conformance/T.trc");
  auto r = read_trc(::keypose::testing::read_bytes(path));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Take& t = *r;
  EXPECT_EQ(t.frame_count(), 89);
  EXPECT_EQ(t.marker_count(), 41);
  EXPECT_DOUBLE_EQ(t.fps, 30.0);
  // Frame 1, LFHD (the 41st marker): -272.17197 1614.91706 77.66334.
  EXPECT_NEAR(t.positions(0, 120), -0.27217197, kFloatTakeM);
  EXPECT_NEAR(t.positions(0, 121), -0.07766334, 1e-9);
  EXPECT_NEAR(t.positions(0, 122), 1.61491706, kFloatTakeM);
  int lank = -1;
  for (int m = 0; m < t.marker_count(); ++m)
    if (t.labels[m] == "LANK") lank = m;
  ASSERT_GE(lank, 0);
  EXPECT_LT(t.positions(0, 3 * lank + 2), 0.3);
}

TEST(ReadTrcConformance, TruncatedRealFileNamesTheBrokenLine) {
  KEYPOSE_REQUIRE_FILE(path, "conformance/ballet_reduced.trc");
  auto bytes = ::keypose::testing::read_bytes(path);
  const std::string text(bytes.begin(), bytes.end());
  // Cut inside line 9 (the third frame), after its first few values.
  std::size_t at = 0;
  for (int line = 1; line < 9; ++line) at = text.find('\n', at) + 1;
  const std::string cut = text.substr(0, at + 60);
  auto r = read_trc(view(cut));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kMalformedFile);
  EXPECT_EQ(r.error().message.rfind("TRC line 9: expected 123 values, found ", 0), 0u) << r.error().message;
}

}  // namespace
}  // namespace keypose
