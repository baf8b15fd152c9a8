#include "core/io/read_asf_amc.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "support/take_access.h"
#include "support/test_data.h"

namespace keypose {
namespace {

using testing::read_bytes;

using testing::bytes_of;
using testing::joint_at;
using testing::label_index;

constexpr double kCmuUnit = 0.0254 / 0.45;  // metres per ASF unit at ":units length 0.45"

// File (Y up, ASF units) → metres, Z up.
Eigen::Vector3d converted(double x, double y, double z, double unit = kCmuUnit) {
  return Eigen::Vector3d(x, -z, y) * unit;
}

// A root, a bone "a" 2 units along +X whose axis is turned 90° about Z, and its child "b" 1 unit along +Y.
const char* kTinyAsf =
    ":version 1.10\n"
    ":name tiny\n"
    ":units\n"
    "  mass 1.0\n"
    "  length 0.45\n"
    "  angle deg\n"
    ":root\n"
    "   order TX TY TZ RX RY RZ\n"
    "   axis XYZ\n"
    "   position 0 0 0\n"
    "   orientation 0 0 0\n"
    ":bonedata\n"
    "  begin\n"
    "     id 1\n"
    "     name a\n"
    "     direction 1 0 0\n"
    "     length 2\n"
    "     axis 0 0 90 XYZ\n"
    "    dof rx\n"
    "    limits (-180.0 180.0)\n"
    "  end\n"
    "  begin\n"
    "     id 2\n"
    "     name b\n"
    "     direction 0 2 0\n"
    "     length 1\n"
    "     axis 0 0 0 XYZ\n"
    "    dof rx rz\n"
    "    limits (-180.0 180.0)\n"
    "           (-180.0 180.0)\n"
    "  end\n"
    ":hierarchy\n"
    "  begin\n"
    "    root a\n"
    "    a b\n"
    "  end\n";

const char* kTinyAmc =
    "#!OML:ASF tiny.asf\n"
    ":FULLY-SPECIFIED\n"
    ":DEGREES\n"
    "1\n"
    "root 1 2 3 0 0 0\n"
    "a 0\n"
    "b 0 0\n"
    "2\n"
    "root 1 2 3 0 90 0\n"
    "a 90\n"
    "b 0 90\n";

TEST(ReadAsfAmc, ForwardKinematicsTheCmuWay) {
  auto result = read_asf_amc(bytes_of(kTinyAsf), bytes_of(kTinyAmc));
  ASSERT_TRUE(result.ok()) << result.error().message;
  const Take& take = *result;
  EXPECT_EQ(take.format, "amc");
  EXPECT_EQ(take.subject, "tiny");
  EXPECT_EQ(take.frame_count(), 2);
  EXPECT_DOUBLE_EQ(take.fps, 120.0);
  EXPECT_EQ(take.source_unit, "in/0.45");
  EXPECT_EQ(take.source_up_axis, 'y');
  ASSERT_EQ(take.labels, (std::vector<std::string>{"root", "a", "b", "b_end"}));
  EXPECT_TRUE((take.valid == 1).all());
  // Frame 1, no rotation: a from the root (1,2,3) to (3,2,3); b from there to (3,3,3) (direction normalised).
  EXPECT_EIGEN_NEAR(joint_at(take, "root", 0), converted(1, 2, 3), kFloatTakeM);
  EXPECT_EIGEN_NEAR(joint_at(take, "a", 0), converted(1, 2, 3), kFloatTakeM);
  EXPECT_EIGEN_NEAR(joint_at(take, "b", 0), converted(3, 2, 3), kFloatTakeM);
  EXPECT_EIGEN_NEAR(joint_at(take, "b_end", 0), converted(3, 3, 3), kFloatTakeM);
  // Frame 2: the root turns Ry(90). a's rx 90 acts about its axis frame's X, which C = Rz(90) makes world +Y:
  // C·Rx(90)·C⁻¹ = Ry(90), so a's world rotation is Ry(180) and a runs from (1,2,3) to (−1,2,3). b: rz 90
  // (axis identity) turns +Y to −X, Ry(180) turns that to +X: b_end at (0,2,3).
  EXPECT_EIGEN_NEAR(joint_at(take, "b", 1), converted(-1, 2, 3), kFloatTakeM);
  EXPECT_EIGEN_NEAR(joint_at(take, "b_end", 1), converted(0, 2, 3), kFloatTakeM);
}

TEST(ReadAsfAmc, RadiansAndTheFrameRateOption) {
  std::string amc = kTinyAmc;
  amc.replace(amc.find(":DEGREES"), 8, ":RADIANS");
  amc.replace(amc.find("0 90 0\na 90\nb 0 90"), 18,
              "0 1.5707963267948966 0\na 1.5707963267948966\nb 0 1.5707963267948966");
  AsfAmcOptions options;
  options.fps = 60;
  auto take = read_asf_amc(bytes_of(kTinyAsf), bytes_of(amc), options);
  ASSERT_TRUE(take.ok()) << take.error().message;
  EXPECT_DOUBLE_EQ(take->fps, 60.0);
  EXPECT_EIGEN_NEAR(joint_at(*take, "b_end", 1), converted(0, 2, 3), kFloatTakeM);
  options.fps = 0;
  EXPECT_EQ(read_asf_amc(bytes_of(kTinyAsf), bytes_of(amc), options).error().code,
            ErrorCode::kInvalidArgument);
}

TEST(ReadAsfAmc, AsfNameForAmcFollowsCmuNaming) {
  EXPECT_EQ(asf_name_for_amc("05_02.amc"), "05.asf");
  EXPECT_EQ(asf_name_for_amc("data/cmu/60_12.amc"), "data/cmu/60.asf");
  EXPECT_EQ(asf_name_for_amc("C:\\mocap\\61_12.AMC"), "C:\\mocap\\61.asf");
  EXPECT_EQ(asf_name_for_amc("walk.amc"), "walk.asf");
}

// ---- Bad input
// -----------------------------------------------------------------------------------------------

Error error_of(const std::string& asf, const std::string& amc) {
  auto result = read_asf_amc(bytes_of(asf), bytes_of(amc));
  EXPECT_FALSE(result.ok());
  return result.ok() ? Error{ErrorCode::kInvalidArgument, ""} : result.error();
}

TEST(ReadAsfAmc, UnknownBoneInAmcNamesTheLine) {
  std::string amc = kTinyAmc;
  amc.replace(amc.find("b 0 90"), 6, "c 0 90");
  const Error e = error_of(kTinyAsf, amc);
  EXPECT_EQ(e.code, ErrorCode::kMalformedFile);
  EXPECT_EQ(e.message, "AMC line 11: unknown bone 'c' in frame 2 (not in the ASF)");
}

TEST(ReadAsfAmc, WrongValueCountNamesBoneDofsAndFrame) {
  std::string amc = kTinyAmc;
  amc.replace(amc.find("b 0 90"), 6, "b 0");
  EXPECT_EQ(error_of(kTinyAsf, amc).message,
            "AMC line 11: bone 'b' has 2 degrees of freedom (rx rz), frame 2 gives 1 values");
  amc = kTinyAmc;
  amc.replace(amc.find("root 1 2 3 0 0 0"), 16, "root 1 2 3 0 0");
  EXPECT_EQ(error_of(kTinyAsf, amc).message,
            "AMC line 5: bone 'root' has 6 degrees of freedom (tx ty tz rx ry rz), frame 1 gives 5 values");
}

TEST(ReadAsfAmc, NonFiniteValuesAndEmptyFilesAreRefused) {
  std::string amc = kTinyAmc;
  amc.replace(amc.find("a 90"), 4, "a NaN");
  EXPECT_EQ(error_of(kTinyAsf, amc).message,
            "AMC line 10: value 1 of bone 'a' in frame 2 is not a finite number ('NaN')");
  EXPECT_EQ(error_of(kTinyAsf, "").code, ErrorCode::kEmptyInput);
  EXPECT_EQ(error_of("", kTinyAmc).code, ErrorCode::kEmptyInput);
  const Error no_frames = error_of(kTinyAsf, "#!OML:ASF tiny.asf\n:FULLY-SPECIFIED\n:DEGREES\n");
  EXPECT_EQ(no_frames.code, ErrorCode::kEmptyInput);
  EXPECT_EQ(no_frames.message, "AMC: no frames");
  EXPECT_EQ(error_of(kTinyAsf, ":DEGREES\na 0\n").message, "AMC line 2: 'a' before the first frame number");
}

TEST(ReadAsfAmc, TruncatedAndInconsistentAsfAreRefused) {
  const std::string full = kTinyAsf;
  // Cut inside the second bone.
  EXPECT_EQ(error_of(full.substr(0, full.find("     direction 0 2 0")), kTinyAmc).message,
            "ASF line 22: bone 'b' has no 'end' (file truncated?)");
  EXPECT_EQ(error_of(full.substr(0, full.find(":hierarchy")), kTinyAmc).message,
            "ASF: no :hierarchy section (file truncated?)");
  std::string asf = kTinyAsf;
  asf.replace(asf.find("    a b\n"), 8, "    a q\n");
  EXPECT_EQ(error_of(asf, kTinyAmc).message, "ASF line 35: hierarchy names bone 'q' that :bonedata lacks");
  asf = kTinyAsf;
  asf.replace(asf.find("    a b\n"), 8, "");
  EXPECT_EQ(error_of(asf, kTinyAmc).message,
            "ASF line 22: bone 'b' is not connected to the root in :hierarchy");
  asf = kTinyAsf;
  asf.replace(asf.find("length 2\n"), 9, "length two\n");
  EXPECT_EQ(error_of(asf, kTinyAmc).message, "ASF line 17: length must be a number of at least 0");
  asf = kTinyAsf;
  asf.replace(asf.find("dof rx rz"), 9, "dof rx rq");
  EXPECT_EQ(error_of(asf, kTinyAmc).message, "ASF line 28: unknown dof 'rq'");
}

// ---- Real files
// --------------------------------------------------------------------------------------------------

struct AmcFile {
  const char* asf;
  const char* amc;
  int frames;
};

const AmcFile kFiles[] = {
    {"cmu-amc/05.asf", "cmu-amc/05_02.amc", 1123}, {"cmu-amc/05.asf", "cmu-amc/05_03.amc", 434},
    {"cmu-amc/05.asf", "cmu-amc/05_06.amc", 885},  {"cmu-amc/05.asf", "cmu-amc/05_08.amc", 721},
    {"cmu-amc/05.asf", "cmu-amc/05_09.amc", 1143}, {"cmu-amc/05.asf", "cmu-amc/05_10.amc", 817},
    {"cmu-amc/05.asf", "cmu-amc/05_11.amc", 591},  {"cmu-amc/05.asf", "cmu-amc/05_13.amc", 1095},
    {"cmu-amc/05.asf", "cmu-amc/05_20.amc", 1095}, {"cmu-amc/60.asf", "cmu-amc/60_12.amc", 1690},
    {"cmu-amc/61.asf", "cmu-amc/61_12.amc", 1690},
};

TEST(ReadAsfAmc, EveryCmuTakeReadsWithAPlausibleBodyOnTheFloor) {
  for (const AmcFile& file : kFiles) {
    SCOPED_TRACE(file.amc);
    KEYPOSE_REQUIRE_FILE(asf_path, file.asf);
    KEYPOSE_REQUIRE_FILE(amc_path, file.amc);
    EXPECT_EQ(asf_name_for_amc(amc_path), asf_path);
    auto result = read_asf_amc(read_bytes(asf_path), read_bytes(amc_path));
    ASSERT_TRUE(result.ok()) << result.error().message;
    const Take& take = *result;
    EXPECT_EQ(take.frame_count(), file.frames);
    EXPECT_EQ(take.marker_count(), 38);  // root + 30 bones + 7 leaf tips
    EXPECT_DOUBLE_EQ(take.fps, 120.0);
    EXPECT_EQ(take.source_unit, "in/0.45");
    EXPECT_TRUE(take.positions.allFinite());
    // Standing in frame 0: the crown (head_end) 1.45–1.9 m above the lower toe tip; the root 0.85–1.0 m up.
    const double toes = std::min(joint_at(take, "ltoes_end", 0).z(), joint_at(take, "rtoes_end", 0).z());
    const double height = joint_at(take, "head_end", 0).z() - toes;
    EXPECT_GT(height, 1.45);
    EXPECT_LT(height, 1.9);
    EXPECT_GT(joint_at(take, "root", 0).z() - toes, 0.85);
    EXPECT_LT(joint_at(take, "root", 0).z() - toes, 1.0);
    // Feet on the floor at z = 0: the lowest toe tip over the take within ±0.2 m.
    double lowest = INFINITY;
    for (int f = 0; f < take.frame_count(); ++f)
      lowest = std::min({lowest, joint_at(take, "ltoes_end", f).z(), joint_at(take, "rtoes_end", f).z(),
                         joint_at(take, "lfoot", f).z(), joint_at(take, "rfoot", f).z()});
    EXPECT_NEAR(lowest, 0.0, 0.2);
    // FK keeps bone lengths: the left shank (ltibia start = knee, lfoot start = ankle) and the right forearm.
    auto length = [&](const char* a, const char* b, int f) {
      return (joint_at(take, a, f) - joint_at(take, b, f)).norm();
    };
    const double shank = length("ltibia", "lfoot", 0), forearm = length("rradius", "rwrist", 0);
    EXPECT_GT(shank, 0.35);
    EXPECT_LT(shank, 0.5);
    for (int f = 0; f < take.frame_count(); f += 7) {
      ASSERT_NEAR(length("ltibia", "lfoot", f), shank, kFloatTakeM) << f;
      ASSERT_NEAR(length("rradius", "rwrist", f), forearm, kFloatTakeM) << f;
    }
  }
}

TEST(ReadAsfAmc, RootAndTipsMatchTheFileAndAnIndependentForwardKinematics) {
  {
    KEYPOSE_REQUIRE_FILE(asf, "cmu-amc/05.asf");
    KEYPOSE_REQUIRE_FILE(amc, "cmu-amc/05_02.amc");
    auto take = read_asf_amc(read_bytes(asf), read_bytes(amc));
    ASSERT_TRUE(take.ok());
    // Frame 1 of the file: "root 4.32281 16.5929 -15.2362 ...".
    EXPECT_EIGEN_NEAR(joint_at(*take, "root", 0), converted(4.32281, 16.5929, -15.2362), kFloatTakeM);
    // Tips from a separate Python FK over the raw ASF/AMC text (file units, Y up; it does not normalise
    // directions, hence the micrometre tolerance).
    EXPECT_EIGEN_NEAR(joint_at(*take, "lfingers_end", 0), converted(9.22159001, 14.0236527, -16.5533134),
                      1e-6);
    EXPECT_EIGEN_NEAR(joint_at(*take, "ltoes_end", 0), converted(3.1188157, -0.0234322667, -23.5239464),
                      1e-6);
  }
  {
    KEYPOSE_REQUIRE_FILE(asf, "cmu-amc/61.asf");
    KEYPOSE_REQUIRE_FILE(amc, "cmu-amc/61_12.amc");
    auto take = read_asf_amc(read_bytes(asf), read_bytes(amc));
    ASSERT_TRUE(take.ok());
    EXPECT_EIGEN_NEAR(joint_at(*take, "rthumb_end", 500), converted(13.6602141, 24.3147259, -5.9583698),
                      1e-6);
    EXPECT_EIGEN_NEAR(joint_at(*take, "head_end", 500), converted(9.27290819, 26.4579062, -0.869332537),
                      1e-6);
  }
}

TEST(ReadAsfAmc, TheSalsaCoupleIsTwoPeopleSideBySide) {
  KEYPOSE_REQUIRE_FILE(asf60, "cmu-amc/60.asf");
  KEYPOSE_REQUIRE_FILE(amc60, "cmu-amc/60_12.amc");
  KEYPOSE_REQUIRE_FILE(asf61, "cmu-amc/61.asf");
  KEYPOSE_REQUIRE_FILE(amc61, "cmu-amc/61_12.amc");
  auto lead = read_asf_amc(read_bytes(asf60), read_bytes(amc60));
  auto follow = read_asf_amc(read_bytes(asf61), read_bytes(amc61));
  ASSERT_TRUE(lead.ok());
  ASSERT_TRUE(follow.ok());
  ASSERT_EQ(lead->frame_count(), follow->frame_count());
  // Partners dance close: their roots stay within 2 m of each other, yet are never in the same place.
  for (int f = 0; f < lead->frame_count(); f += 10) {
    const double d = (joint_at(*lead, "root", f) - joint_at(*follow, "root", f)).norm();
    EXPECT_LT(d, 2.0) << f;
    EXPECT_GT(d, 0.2) << f;
  }
}

}  // namespace
}  // namespace keypose
