#include "core/io/read_magnetic_csv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/body/magnetic_block_model.h"
#include "core/body/map_markers_to_body.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/read_c3d.h"
#include "core/io/read_take.h"
#include "core/io/write_magnetic_csv.h"
#include "support/take_access.h"
#include "support/test_data.h"

namespace keypose {
namespace {

using testing::bytes_of;

int marker(const char* name) {
  return body_model().index_of(name);
}

// Three frames at 100 fps: every sensor at rest orientation, the waist moving 1 inch along x per frame.
SensorPoses three_frames() {
  SensorPoses poses;
  poses.positions = MatrixRX::Zero(3, 3 * kMagneticSensorCount);
  poses.euler_deg = MatrixRX::Zero(3, 3 * kMagneticSensorCount);
  poses.valid = ValidityRX::Ones(3, kMagneticSensorCount);
  for (int f = 0; f < 3; ++f) poses.positions(f, 0) = f * kMetresPerInch;
  return poses;
}

std::string small_file() {
  MagneticCsvWriteOptions o;
  o.tpose_height_m = table_block_model().reference_height_m;
  o.subject = "dancer 7";
  return write_magnetic_csv(three_frames(), 100, o);
}

// The text with its first occurrence of `from` replaced by `to` (the test fails when `from` is absent).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The text with field `field` (1-based) of the line that follows `line_start` (which begins with "\n") set to
// `value`.
std::string with_field(std::string text, const std::string& line_start, int field, const std::string& value) {
  std::size_t at = text.find(line_start);
  EXPECT_NE(at, std::string::npos) << line_start;
  if (at == std::string::npos) return text;
  ++at;
  for (int f = 1; f < field; ++f) at = text.find(',', at) + 1;
  const std::size_t end = text.find_first_of(",\n", at);
  text.replace(at, end - at, value);
  return text;
}

std::string error_of(const std::string& text, ErrorCode expected) {
  const auto r = read_magnetic_csv(bytes_of(text));
  EXPECT_FALSE(r.ok());
  if (r.ok()) return "";
  EXPECT_EQ(r.error().code, expected) << r.error().message;
  return r.error().message;
}

TEST(ReadMagneticCsv, ReadsTheHeaderAndPlacesTheTableOffsets) {
  const auto r = read_magnetic_csv(bytes_of(small_file()));
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Take& t = *r;
  EXPECT_EQ(t.format, "magnetic-csv");
  EXPECT_EQ(t.frame_count(), 3);
  EXPECT_DOUBLE_EQ(t.fps, 100);
  EXPECT_EQ(t.source_unit, "in");
  EXPECT_EQ(t.source_up_axis, 'z');
  EXPECT_EQ(t.subject, "dancer 7");
  ASSERT_EQ(t.marker_count(), kBodyMarkerCount);
  EXPECT_EQ(t.labels[marker("LTHI")], "LTHI");
  EXPECT_EQ(t.valid.cast<int>().sum(), 3 * kBodyMarkerCount);
  // Frame 2: the waist sensor at x = 2 in, unrotated; LFWT is (-2.6, -5.5, 7.2) in from it.
  EXPECT_EIGEN_NEAR(testing::joint_at(t, "LFWT", 2),
                    Eigen::Vector3d(Eigen::Vector3d(-0.6, -5.5, 7.2) * kMetresPerInch), 1e-8);
  // The labels are the body model's own: every marker maps, none is synthesised.
  const auto mapped = map_markers_to_body(t);
  ASSERT_TRUE(mapped.ok()) << mapped.error().message;
  EXPECT_EQ(mapped->motion.found.cast<int>().sum(), kBodyMarkerCount);
  EXPECT_EQ(mapped->motion.synthesized.cast<int>().sum(), 0);
}

TEST(ReadMagneticCsv, ReadTakeDetectsItByItsFirstLineWhateverTheName) {
  const auto by_content = read_take(bytes_of(small_file()), "capture.txt");
  ASSERT_TRUE(by_content.ok()) << by_content.error().message;
  EXPECT_EQ(by_content->format, "magnetic-csv");
  EXPECT_EQ(detect_motion_format(bytes_of(small_file()), "x.dat"), MotionFormat::kMagneticCsv);
  // A .csv of something else: the reader says what it expected.
  const auto other = read_take(bytes_of("a,b,c\n1,2,3\n"), "table.csv");
  ASSERT_FALSE(other.ok());
  EXPECT_EQ(other.error().code, ErrorCode::kUnsupportedFormat);
  EXPECT_NE(other.error().message.find("keypose-magnetic-csv"), std::string::npos) << other.error().message;
}

TEST(ReadMagneticCsv, YUpFilesAreTurnedToZUpPositionsAndFrames) {
  std::string text = replaced(small_file(), "# up: z", "# up: y");
  const auto r = read_magnetic_csv(bytes_of(text));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->source_up_axis, 'y');
  // Y up (x, y, z) → Z up (x, -z, y), for the sensor position and for the offset the sensor frame carries.
  EXPECT_EIGEN_NEAR(testing::joint_at(*r, "LFWT", 2),
                    Eigen::Vector3d(Eigen::Vector3d(-0.6, -7.2, -5.5) * kMetresPerInch), 1e-8);
}

TEST(ReadMagneticCsv, AMissingOrNaNSensorLeavesItsMarkersInvalid) {
  // Frame 1: the head written as empty fields, NaN in the chest's rz (the 13th field: time, waist 6, chest
  // 6).
  SensorPoses poses = three_frames();
  poses.valid(1, magnetic_sensor_index("head")) = 0;
  MagneticCsvWriteOptions o;
  o.tpose_height_m = 1.6;
  const std::string text = with_field(write_magnetic_csv(poses, 100, o), "\n0.010000,", 13, "NaN");
  const auto r = read_magnetic_csv(bytes_of(text));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->valid(1, marker("LFHD")), 0);
  EXPECT_EQ(r->valid(1, marker("STRN")), 0);
  EXPECT_EQ(r->valid(1, marker("LFWT")), 1);
  EXPECT_EQ(r->valid(0, marker("STRN")), 1);
  EXPECT_EQ(r->valid.cast<int>().sum(), 3 * kBodyMarkerCount - 10);  // head 4 + chest 6 markers in frame 1
}

TEST(ReadMagneticCsv, ErrorsNameTheLineAndColumn) {
  const std::string good = small_file();
  // The column line is line 7 (magic, unit, up, fps, tpose_height, subject); frames are lines 8-10.
  const std::size_t tpose_at = good.find("# tpose_height: ");
  ASSERT_NE(tpose_at, std::string::npos);
  const std::string tpose_line = good.substr(tpose_at, good.find('\n', tpose_at) - tpose_at);
  EXPECT_EQ(tpose_line, "# tpose_height: 64.763780");  // 1.645 m in inches
  EXPECT_EQ(error_of("", ErrorCode::kEmptyInput), "magnetic CSV: the input is empty");
  EXPECT_EQ(error_of("time,x\n1,2\n", ErrorCode::kUnsupportedFormat).rfind("magnetic CSV line 1:", 0), 0u);
  // Truncated: the last line cut in the middle.
  const std::string truncated = good.substr(0, good.size() - 200);
  EXPECT_NE(error_of(truncated, ErrorCode::kMalformedFile).find("line 10: expected 67 fields, found"),
            std::string::npos);
  // A column too many in one frame.
  const std::string extra = replaced(good, "\n0.010000,", "\n0.010000,1,");
  EXPECT_EQ(error_of(extra, ErrorCode::kMalformedFile), "magnetic CSV line 9: expected 67 fields, found 68");
  // A bad number names its column.
  const std::string bad = with_field(good, "\n0.020000,", 3, "0.0x0000");
  EXPECT_EQ(error_of(bad, ErrorCode::kMalformedFile),
            "magnetic CSV line 10, column 3 (waist_y): '0.0x0000' is not a finite number");
  EXPECT_NE(error_of(replaced(good, "\n0.020000,", "\ninf,"), ErrorCode::kMalformedFile)
                .find("line 10, column 1 (time): 'inf'"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(good, "\n0.020000,", "\nNaN,"), ErrorCode::kMalformedFile)
                .find("line 10, column 1 (time)"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(good, "\n0.020000,", "\n0.005,"), ErrorCode::kMalformedFile)
                .find("is not after the previous frame's time"),
            std::string::npos);
  // Columns: unknown, twice, missing.
  EXPECT_EQ(
      error_of(replaced(good, ",head_rz", ",head_rq"), ErrorCode::kMalformedFile),
      "magnetic CSV line 7, column 19 (head_rq): unknown column (expected time and <sensor>_x _y _z _rx _ry "
      "_rz for the 11 sensors)");
  EXPECT_NE(error_of(replaced(good, ",head_rz", ",head_ry"), ErrorCode::kMalformedFile).find("named twice"),
            std::string::npos);
  // Keys.
  EXPECT_EQ(error_of(replaced(good, tpose_line + "\n", ""), ErrorCode::kMalformedFile),
            "magnetic CSV line 6: the header has no '# tpose_height: ...' line");
  EXPECT_EQ(error_of(replaced(good, "# unit: in", "# unit: furlong"), ErrorCode::kMalformedFile),
            "magnetic CSV line 2: unit is 'furlong', not one of m, cm, mm, in");
  EXPECT_EQ(error_of(replaced(good, tpose_line, "# tpose_height: -3"), ErrorCode::kMalformedFile),
            "magnetic CSV line 5: tpose_height is '-3', not a positive number");
  EXPECT_EQ(error_of(replaced(good, tpose_line, "# tpose_height: 1"), ErrorCode::kMalformedFile),
            "magnetic CSV line 5: tpose_height is '1' in, not a person's height (0.2 to 5 m)");
  // No frames; every sample NaN.
  const std::string header_only = good.substr(0, good.find("\n0.000000,") + 1);
  EXPECT_NE(error_of(header_only, ErrorCode::kEmptyInput).find("no frames"), std::string::npos);
  SensorPoses none = three_frames();
  none.valid.setZero();
  MagneticCsvWriteOptions o;
  o.tpose_height_m = 1.6;
  EXPECT_NE(error_of(write_magnetic_csv(none, 100, o), ErrorCode::kEmptyInput).find("no sensor sample"),
            std::string::npos);
}

TEST(ReadMagneticCsv, PartialOffsetsAreRefused) {
  const std::string text =
      replaced(small_file(), "# subject: dancer 7\n", "# subject: dancer 7\n# offset: LFHD 1 2 3\n");
  EXPECT_NE(error_of(text, ErrorCode::kMalformedFile).find("line 7: the file gives offsets for 1 markers"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(small_file(), "# subject: dancer 7\n", "# offset: XYZ 1 2 3\n"),
                     ErrorCode::kMalformedFile)
                .find("'XYZ', which is not a body-model marker"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(small_file(), "# subject: dancer 7\n", "# offset: LFHD 1 2 3e300\n"),
                     ErrorCode::kMalformedFile)
                .find("line 6: offset of LFHD: '3e300' inches is further than a body reaches"),
            std::string::npos);
}

// The converter on real data: an optical take mapped onto the body, its 11 block frames derived from the
// markers, the offsets measured in those frames, written as magnetic CSV, read back and converted.
struct RoundTrip {
  BodyMotion body;
  Take back;
  double height = 0;
};

RoundTrip round_trip(const std::string& path, bool one_frame_offsets) {
  RoundTrip out;
  auto take = read_c3d(testing::read_bytes(path));
  EXPECT_TRUE(take.ok()) << take.error().message;
  if (!take.ok()) return out;
  PrepareOptions prepare;
  prepare.smooth_sigma_s = 0;
  auto body = prepare_body_motion(*take, prepare);
  EXPECT_TRUE(body.ok()) << body.error().message;
  if (!body.ok()) return out;
  out.body = *body;
  const MatrixRX positions = out.body.positions.cast<double>();  // the block model's stages take doubles
  const SensorPoses poses = derive_sensor_poses(positions);
  EXPECT_EQ(poses.valid.cast<int>().sum(), poses.valid.size());
  out.height = head_height(positions, 0);
  SensorPoses first;
  first.positions = poses.positions.topRows(1);
  first.euler_deg = poses.euler_deg.topRows(1);
  first.valid = poses.valid.topRows(1);
  const MagneticBlockModel model = one_frame_offsets
                                       ? measure_block_model(positions.topRows(1), first, out.height)
                                       : measure_block_model(positions, poses, out.height);
  MagneticCsvWriteOptions o;
  o.tpose_height_m = out.height;
  o.offsets = &model;
  o.subject = "hdm05 bd";
  const std::string csv = write_magnetic_csv(poses, out.body.fps, o);
  auto back = read_take(bytes_of(csv), "bd.csv");
  EXPECT_TRUE(back.ok()) << back.error().message;
  if (back.ok()) out.back = *back;
  return out;
}

// Per marker: the largest and the RMS distance (m) between the converted and the original position over the
// frames where the converted marker is valid.
struct MarkerErrors {
  Eigen::VectorXd max = Eigen::VectorXd::Zero(kBodyMarkerCount);
  Eigen::VectorXd rms = Eigen::VectorXd::Zero(kBodyMarkerCount);
};
MarkerErrors errors_per_marker(const RoundTrip& rt) {
  MarkerErrors e;
  Eigen::VectorXd count = Eigen::VectorXd::Zero(kBodyMarkerCount);
  for (int f = 0; f < rt.back.frame_count(); ++f)
    for (int b = 0; b < kBodyMarkerCount; ++b) {
      if (!rt.back.valid(f, b)) continue;
      const double d = (rt.back.positions.block<1, 3>(f, 3 * b).cast<double>() -
                        rt.body.positions.block<1, 3>(f, 3 * b).cast<double>())
                           .norm();
      e.max[b] = std::max(e.max[b], d);
      e.rms[b] += d * d;
      count[b] += 1;
    }
  e.rms = (e.rms.array() / count.array().max(1)).sqrt();
  return e;
}

constexpr const char* kRealC3d = "hdm05-cmu/HDM_bd_05-01_01_120.c3d";

TEST(ReadMagneticCsv, RealTakeOffsetsOfOneFrameGiveThatFrameBackExactly) {
  KEYPOSE_REQUIRE_FILE(path, kRealC3d);
  const RoundTrip rt = round_trip(path, true);
  ASSERT_EQ(rt.back.frame_count(), rt.body.positions.rows());
  EXPECT_NEAR(rt.back.fps, rt.body.fps, 1e-6);
  EXPECT_EQ(rt.back.valid.cast<int>().sum(), rt.back.valid.size());
  // Frame 0 holds only the CSV's rounding (1e-6 in, 1e-6 degrees): every marker within 0.01 mm.
  EXPECT_EIGEN_NEAR(rt.back.positions.row(0), rt.body.positions.row(0), 1e-5);
}

// Prints every marker's error and checks the markers on a sensor; returns the errors for the file's own
// bounds.
MarkerErrors round_trip_errors(const std::string& path) {
  const RoundTrip rt = round_trip(path, false);
  EXPECT_EQ(rt.back.frame_count(), rt.body.positions.rows());
  if (rt.back.frame_count() != rt.body.positions.rows()) return {};
  const MarkerErrors e = errors_per_marker(rt);
  for (int b = 0; b < kBodyMarkerCount; ++b)
    std::printf("%s: %-4s on %-11s max %6.1f mm, rms %6.1f mm\n",
                path.substr(path.find_last_of('/') + 1).c_str(), body_model().markers[b].name.c_str(),
                magnetic_sensor_names()[table_block_model().sensor[b]].c_str(), 1000 * e.max[b],
                1000 * e.rms[b]);
  // Markers on their sensor come back to the CSV's rounding.
  for (const char* n : {"RKNE", "LKNE", "RHEE", "LHEE", "RELB", "LELB"})
    EXPECT_LT(e.max[marker(n)], 1e-5) << n;
  return e;
}

// The shoulders slide on the thorax, the fingers flex and the foot markers move with the toes: that is the
// block model's own error (printed, not bounded). Measured maxima on HDM_bd_05-01_01_120: shoulders 42-77 mm,
// fingers 57-58 mm, ankles and toes 8-29 mm, LTHI 16 mm.
TEST(ReadMagneticCsv, RealTakeRoundTripKeepsRigidBlocksWithinMillimetres) {
  KEYPOSE_REQUIRE_FILE(path, kRealC3d);
  const MarkerErrors e = round_trip_errors(path);
  // This HDM05 take's head band, pelvis and thorax midline markers keep their shape: within 1 mm in every
  // frame (measured 0.1 mm); the wrist bars within 1 cm (measured 5 mm).
  for (const char* n :
       {"LFHD", "RFHD", "LBHD", "RBHD", "C7", "T10", "CLAV", "STRN", "LFWT", "RFWT", "LBWT", "RBWT"})
    EXPECT_LT(e.max[marker(n)], 0.001) << n;
  for (const char* n : {"RWRA", "RWRB", "LWRA", "LWRB"}) EXPECT_LT(e.max[marker(n)], 0.01) << n;
}

TEST(ReadMagneticCsv, RealChoreonetTakeRoundTripKeepsTheHeadBandWithinMillimetres) {
  KEYPOSE_REQUIRE_FILE(path, "choreonet/c3d/1.c3d");
  const MarkerErrors e = round_trip_errors(path);
  // Raw Vicon with skin motion and filled gaps: only the head band is rigid here (measured max 2.1 mm). The
  // thorax midline (max 13-29 mm) and the pelvis (11-19 mm) deform; their RMS stays under 1 cm.
  for (const char* n : {"LFHD", "RFHD", "LBHD", "RBHD"}) EXPECT_LT(e.max[marker(n)], 0.003) << n;
  for (const char* n : {"C7", "T10", "CLAV", "STRN", "LFWT", "RFWT", "LBWT", "RBWT"})
    EXPECT_LT(e.rms[marker(n)], 0.01) << n;
}

}  // namespace
}  // namespace keypose
