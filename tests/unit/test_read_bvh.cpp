#include "core/io/read_bvh.h"

#include <cmath>
#include <cstring>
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

// File Y up, unit u → Z up metres: (x, y, z) → (x, −z, y).
Eigen::Vector3d y_up_to_z_up(double x, double y, double z, double unit) {
  return Eigen::Vector3d(x, -z, y) * unit;
}

// A two-bone arm: root at (1, 2, 3) cm, a child 10 cm along X, an End Site 5 cm along X.
const char* kTinyBvh =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Arm\n"
    "  {\n"
    "    OFFSET 10 0 0\n"
    "    CHANNELS 3 Xrotation Yrotation Zrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 5 0 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.01\n"
    "1 2 3 0 0 0 0 0 0\n"
    "1 2 3 90 0 0 0 90 0\n";

TEST(ReadBvh, ForwardKinematicsOfATinySkeletonInCentimetres) {
  BvhOptions options;
  options.unit = "cm";
  auto result = read_bvh(bytes_of(kTinyBvh), options);
  ASSERT_TRUE(result.ok()) << result.error().message;
  const Take& take = *result;
  EXPECT_EQ(take.format, "bvh");
  EXPECT_EQ(take.frame_count(), 2);
  EXPECT_DOUBLE_EQ(take.fps, 100.0);
  ASSERT_EQ(take.labels, (std::vector<std::string>{"Hips", "Arm", "Arm_end"}));
  EXPECT_EQ(take.source_unit, "cm");
  EXPECT_EQ(take.source_up_axis, 'y');
  EXPECT_TRUE((take.valid == 1).all());
  // Frame 0, no rotation: file (1,2,3), (11,2,3), (16,2,3) cm.
  EXPECT_EIGEN_NEAR(joint_at(take, "Hips", 0), y_up_to_z_up(1, 2, 3, 0.01), kFloatTakeM);
  EXPECT_EIGEN_NEAR(joint_at(take, "Arm", 0), y_up_to_z_up(11, 2, 3, 0.01), kFloatTakeM);
  EXPECT_EIGEN_NEAR(joint_at(take, "Arm_end", 0), y_up_to_z_up(16, 2, 3, 0.01), kFloatTakeM);
  // Frame 1: the root turns 90° about Z, so the arm points along +Y: Arm at (1, 12, 3). The arm's own 90°
  // about its Y turns its local X to −Z; in the root's frame (Rz 90) −Z stays −Z: the end site at (1, 12,
  // −2).
  EXPECT_EIGEN_NEAR(joint_at(take, "Arm", 1), y_up_to_z_up(1, 12, 3, 0.01), kFloatTakeM);
  EXPECT_EIGEN_NEAR(joint_at(take, "Arm_end", 1), y_up_to_z_up(1, 12, -2, 0.01), kFloatTakeM);
}

TEST(ReadBvh, RotationOrderFollowsTheChannelOrderOfEachJoint) {
  // The same angles (Z 90, X 90) in two orders: Rz·Rx and Rx·Rz map the local X axis differently.
  auto make = [](const char* order) {
    return std::string("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 3 ") + order +
           "\n End Site\n {\n  OFFSET 1 0 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.5\n" +
           (std::string(order) == "Zrotation Xrotation Yrotation" ? "90 90 0\n" : "90 0 90\n");
  };
  BvhOptions options;
  options.unit = "m";
  options.up_axis = 'z';
  auto zx = read_bvh(bytes_of(make("Zrotation Xrotation Yrotation")), options);  // Rz(90)·Rx(90)·x = +Y
  auto xz = read_bvh(bytes_of(make("Xrotation Yrotation Zrotation")), options);  // Rx(90)·Rz(90)·x = +Z
  ASSERT_TRUE(zx.ok()) << zx.error().message;
  ASSERT_TRUE(xz.ok()) << xz.error().message;
  EXPECT_EIGEN_NEAR(joint_at(*zx, "A_end", 0), Eigen::Vector3d(0, 1, 0), 1e-12);
  EXPECT_EIGEN_NEAR(joint_at(*xz, "A_end", 0), Eigen::Vector3d(0, 0, 1), 1e-12);
  EXPECT_EQ(zx->source_up_axis, 'z');
}

TEST(ReadBvh, PositionChannelsReplaceTheOffset) {
  const std::string text =
      "HIERARCHY\nROOT R\n{\n OFFSET 50 60 70\n CHANNELS 3 Xposition Yposition Zposition\n JOINT C\n {\n"
      "  OFFSET 100 100 100\n  CHANNELS 3 Yposition Xrotation Zrotation\n  End Site\n  {\n   OFFSET 0 0 1\n  "
      "}\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.04\n1 2 3 7 0 0\n";
  BvhOptions options;
  options.unit = "m";
  options.up_axis = 'z';
  auto take = read_bvh(bytes_of(text), options);
  ASSERT_TRUE(take.ok()) << take.error().message;
  EXPECT_EIGEN_NEAR(joint_at(*take, "R", 0), Eigen::Vector3d(1, 2, 3), 1e-12);
  EXPECT_EIGEN_NEAR(joint_at(*take, "C", 0), Eigen::Vector3d(101, 9, 103), 1e-12);  // Y from the channel
  EXPECT_NEAR(take->fps, 25.0, 1e-9);
}

TEST(ReadBvh, BracesOnTheJointLineAndWindowsLineEndsAreRead) {
  std::string text = kTinyBvh;
  for (const char* head : {"ROOT Hips\n", "JOINT Arm\n", "End Site\n"}) {
    const std::size_t at = text.find(head);
    const std::size_t brace = text.find('{', at);
    text.replace(at, brace + 1 - at, std::string(head, std::strlen(head) - 1) + " {");
  }
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  BvhOptions options;
  options.unit = "cm";
  auto take = read_bvh(bytes_of(crlf), options);
  ASSERT_TRUE(take.ok()) << take.error().message;
  EXPECT_EQ(take->labels, (std::vector<std::string>{"Hips", "Arm", "Arm_end"}));
  EXPECT_EIGEN_NEAR(joint_at(*take, "Arm_end", 1), y_up_to_z_up(1, 12, -2, 0.01), kFloatTakeM);
}

TEST(ReadBvh, GuessesTheUnitFromTheSkeletonsHeight) {
  // A 1.7-unit-high stick: metres. Scaled by 100: centimetres; by 30: the Acclaim unit.
  auto stick = [](double height) {
    return "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n End Site\n {\n  "
           "OFFSET 0 " +
           std::to_string(height) + " 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n";
  };
  for (auto [height, unit] : std::vector<std::pair<double, std::string>>{
           {1.7, "m"}, {170, "cm"}, {1700, "mm"}, {66, "in"}, {29, "in/0.45"}}) {
    auto take = read_bvh(bytes_of(stick(height)));
    ASSERT_TRUE(take.ok()) << take.error().message;
    EXPECT_EQ(take->source_unit, unit) << height;
    ASSERT_FALSE(take->warnings.empty());
    EXPECT_NE(take->warnings[0].find("guessed as " + unit), std::string::npos) << take->warnings[0];
  }
}

// ---- Bad input: precise messages --------------------------------------------------------------------------

std::string error_of(const std::string& text, ErrorCode expected) {
  auto result = read_bvh(bytes_of(text));
  EXPECT_FALSE(result.ok());
  if (result.ok()) return "";
  EXPECT_EQ(result.error().code, expected) << result.error().message;
  return result.error().message;
}

TEST(ReadBvh, EmptyAndNonBvhInputAreRefused) {
  EXPECT_NE(error_of("", ErrorCode::kEmptyInput).find("empty"), std::string::npos);
  EXPECT_NE(error_of("  \n\t\n", ErrorCode::kEmptyInput).find("white space"), std::string::npos);
  EXPECT_EQ(error_of("\n\nPATH 1 2 3\n", ErrorCode::kUnsupportedFormat),
            "BVH line 3: not a BVH file (expected HIERARCHY, found 'PATH')");
  EXPECT_TRUE(looks_like_bvh(bytes_of(kTinyBvh)));
  EXPECT_FALSE(looks_like_bvh(bytes_of("{\"format\": 1}")));
}

TEST(ReadBvh, AFrameWithTooFewValuesNamesTheLineAndTheJoint) {
  std::string text = kTinyBvh;
  text.replace(text.find("1 2 3 90 0 0 0 90 0"), 19, "1 2 3 90 0 0 0 90");
  EXPECT_EQ(error_of(text, ErrorCode::kMalformedFile),
            "BVH line 20: frame 2 has 8 values, the hierarchy declares 9 channels: JOINT 'Arm' declares 3 "
            "channels, "
            "frame 2 has 2 values for it");
  text = kTinyBvh;
  text.replace(text.find("1 2 3 0 0 0 0 0 0"), 17, "1 2 3 0 0 0 0 0 0 0");
  EXPECT_EQ(error_of(text, ErrorCode::kMalformedFile),
            "BVH line 19: frame 1 has 10 values, the hierarchy declares 9 channels");
}

TEST(ReadBvh, NonFiniteValuesAreRefusedWithTheirPlace) {
  std::string text = kTinyBvh;
  text.replace(text.find("1 2 3 90 0 0 0 90 0"), 19, "1 2 3 90 nan 0 0 90 0");
  EXPECT_EQ(error_of(text, ErrorCode::kMalformedFile),
            "BVH line 20: value 5 of frame 2 is not a finite number ('nan')");
  text = kTinyBvh;
  text.replace(text.find("OFFSET 10 0 0"), 13, "OFFSET 10 inf 0");
  EXPECT_EQ(error_of(text, ErrorCode::kMalformedFile),
            "BVH line 8: OFFSET of 'Arm': 'inf' is not a finite number");
}

TEST(ReadBvh, TruncatedFilesAreRefused) {
  const std::string full = kTinyBvh;
  // Cut inside the motion: the second frame line is missing.
  EXPECT_EQ(error_of(full.substr(0, full.find("1 2 3 90")), ErrorCode::kMalformedFile),
            "BVH line 19: 'Frames: 2' but only 1 frame lines follow (file truncated?)");
  // Cut inside the hierarchy.
  EXPECT_EQ(error_of(full.substr(0, full.find("    End Site")), ErrorCode::kMalformedFile),
            "BVH line 6: JOINT 'Arm' is not closed (file truncated?)");
  EXPECT_EQ(error_of(full.substr(0, full.find("MOTION")), ErrorCode::kMalformedFile),
            "BVH line 15: no MOTION section (file truncated?)");
}

TEST(ReadBvh, StructuralErrorsNameTheLine) {
  std::string text = kTinyBvh;
  text.replace(text.find("CHANNELS 3 Xrotation Yrotation Zrotation"), 40, "CHANNELS 3 Xrotation Yrotation");
  EXPECT_EQ(error_of(text, ErrorCode::kMalformedFile),
            "BVH line 9: CHANNELS of 'Arm' declares 3 channels but names 2");
  text = kTinyBvh;
  text.replace(text.find("Zrotation\n    End"), 9, "Wrotation");
  EXPECT_EQ(error_of(text, ErrorCode::kMalformedFile), "BVH line 9: unknown channel 'Wrotation' of 'Arm'");
  text = kTinyBvh;
  text.replace(text.find("Frame Time: 0.01"), 16, "Frame Time: 0");
  EXPECT_EQ(error_of(text, ErrorCode::kMalformedFile), "BVH line 18: Frame Time must be positive, not 0");
  text = kTinyBvh;
  text.replace(text.find("Frames: 2"), 9, "Frames: 0");
  EXPECT_EQ(error_of(text, ErrorCode::kEmptyInput), "BVH line 17: the file declares 0 frames");
}

// ---- Real files -------------------------------------------------------------------------------------------

struct BvhFile {
  const char* path;
  int frames;
  double fps;
  int joints;  // ROOT + JOINT + End Site (SOURCE.txt)
  const char* unit;
  const char* left_foot;
  const char* left_knee;
};

const BvhFile kFiles[] = {
    {"bvh/bandai-namco/dataset-1_dance-short_normal_001.bvh", 1901, 30.0, 27, "cm", "Foot_L", "LowerLeg_L"},
    {"bvh/bandai-namco/dataset-1_walk_feminine_001.bvh", 277, 30.0, 27, "cm", "Foot_L", "LowerLeg_L"},
    {"bvh/bandai-namco/dataset-1_walk_happy_001.bvh", 213, 30.0, 27, "cm", "Foot_L", "LowerLeg_L"},
    {"bvh/bandai-namco/dataset-1_walk_normal_001.bvh", 195, 30.0, 27, "cm", "Foot_L", "LowerLeg_L"},
    {"bvh/bandai-namco/dataset-1_walk_tired_001.bvh", 247, 30.0, 27, "cm", "Foot_L", "LowerLeg_L"},
    {"bvh/bandai-namco/dataset-2_walk_active_001.bvh", 207, 30.0, 27, "cm", "Foot_L", "LowerLeg_L"},
    {"bvh/bandai-namco/dataset-2_walk_normal_001.bvh", 273, 30.0, 27, "cm", "Foot_L", "LowerLeg_L"},
    {"bvh/xia-style/angry_13_000.bvh", 140, 120.0, 38, "in/0.45", "LeftFoot", "LeftLeg"},
    {"bvh/xia-style/depressed_13_000.bvh", 189, 120.0, 38, "in/0.45", "LeftFoot", "LeftLeg"},
    {"bvh/xia-style/old_13_000.bvh", 189, 120.0, 38, "in/0.45", "LeftFoot", "LeftLeg"},
    {"bvh/xia-style/neutral_01_000.bvh", 327, 120.0, 38, "in/0.45", "LeftFoot", "LeftLeg"},
    {"bvh/xia-style/sexy_01_000.bvh", 258, 120.0, 38, "in/0.45", "LeftFoot", "LeftLeg"},
    {"bvh/xia-style/strutting_01_000.bvh", 297, 120.0, 38, "in/0.45", "LeftFoot", "LeftLeg"},
    {"bvh/parser-tests/test_freebvh.bvh", 69, 30.0, 70, "cm", "mixamorig:LeftFoot", "mixamorig:LeftLeg"},
    {"bvh/parser-tests/test_mocapbank.bvh", 455, 30.0, 24, "cm", "LeftAnkle", "LeftKnee"},
    {"bvh/parser-tests/AV_8Walk_Meredith_HVHA_Rep1.bvh", 1064, 120.0, 30, "in", "LeftFoot", "LeftLeg"},
};

TEST(ReadBvh, EveryRealFileReadsWithPlausibleSizeFloorAndRigidBones) {
  for (const BvhFile& file : kFiles) {
    SCOPED_TRACE(file.path);
    KEYPOSE_REQUIRE_FILE(path, file.path);
    auto result = read_bvh(read_bytes(path));
    ASSERT_TRUE(result.ok()) << result.error().message;
    const Take& take = *result;
    EXPECT_EQ(take.frame_count(), file.frames);
    EXPECT_NEAR(take.fps, file.fps, 0.01);
    EXPECT_EQ(take.marker_count(), file.joints);
    EXPECT_EQ(take.positions.cols(), 3 * file.joints);
    EXPECT_EQ(take.source_unit, file.unit);
    EXPECT_TRUE(take.positions.allFinite());
    // Vertical extent of the joints (ankle/toe joint to head joint, not the crown): 1.2–2.0 m in every
    // frame's median; the floor at z = 0 (all these files put it there): the lowest joint within ±0.05 m.
    std::vector<double> extents;
    double lowest = INFINITY;
    for (int f = 0; f < take.frame_count(); ++f) {
      double lo = INFINITY, hi = -INFINITY;
      for (int j = 0; j < take.marker_count(); ++j) {
        lo = std::min<double>(lo, take.positions(f, 3 * j + 2));
        hi = std::max<double>(hi, take.positions(f, 3 * j + 2));
      }
      extents.push_back(hi - lo);
      lowest = std::min(lowest, lo);
    }
    std::sort(extents.begin(), extents.end());
    EXPECT_GT(extents[extents.size() / 2], 1.2);
    EXPECT_LT(extents[extents.size() / 2], 2.0);
    EXPECT_NEAR(lowest, 0.0, 0.05);
    // The shank (knee to ankle) keeps its length in every frame, and it is a human shank (0.3–0.5 m).
    const int knee = label_index(take, file.left_knee), foot = label_index(take, file.left_foot);
    ASSERT_GE(knee, 0);
    ASSERT_GE(foot, 0);
    const double shank0 =
        (take.positions.block<1, 3>(0, 3 * knee) - take.positions.block<1, 3>(0, 3 * foot)).norm();
    EXPECT_GT(shank0, 0.3);
    EXPECT_LT(shank0, 0.5);
    for (int f = 0; f < take.frame_count(); ++f) {
      const double shank =
          (take.positions.block<1, 3>(f, 3 * knee) - take.positions.block<1, 3>(f, 3 * foot)).norm();
      ASSERT_NEAR(shank, shank0, 1e-6) << "frame " << f;
    }
  }
}

TEST(ReadBvh, RootOfFrameZeroIsTheFilesRootChannelsConverted) {
  {
    KEYPOSE_REQUIRE_FILE(path, "bvh/xia-style/angry_13_000.bvh");
    auto take = read_bvh(read_bytes(path));
    ASSERT_TRUE(take.ok());
    // First line of MOTION: -19.591942 16.333090 -0.452209 (Xposition Yposition Zposition), Acclaim units.
    EXPECT_EIGEN_NEAR(joint_at(*take, "Hips", 0),
                      y_up_to_z_up(-19.591942, 16.333090, -0.452209, 0.0254 / 0.45), kFloatTakeM);
  }
  {
    KEYPOSE_REQUIRE_FILE(path, "bvh/parser-tests/AV_8Walk_Meredith_HVHA_Rep1.bvh");
    auto take = read_bvh(read_bytes(path));
    ASSERT_TRUE(take.ok());
    // The root OFFSET (11.2666 35.4190 -54.3259) is replaced by the channels -6.5115 35.5548 -163.0160
    // (inches).
    EXPECT_EIGEN_NEAR(joint_at(*take, "Hips", 0), y_up_to_z_up(-6.5115, 35.5548, -163.0160, 0.0254),
                      kFloatTakeM);
  }
  {
    KEYPOSE_REQUIRE_FILE(path, "bvh/bandai-namco/dataset-1_walk_normal_001.bvh");
    auto take = read_bvh(read_bytes(path));
    ASSERT_TRUE(take.ok());
    // joint_Root is all zero; Hips carries the placement: -1.71443 90.2704 -407.123 cm.
    EXPECT_EIGEN_NEAR(joint_at(*take, "joint_Root", 0), Eigen::Vector3d::Zero(), 1e-12);
    EXPECT_EIGEN_NEAR(joint_at(*take, "Hips", 0), y_up_to_z_up(-1.71443, 90.2704, -407.123, 0.01),
                      kFloatTakeM);
  }
}

TEST(ReadBvh, EndEffectorsMatchAnIndependentForwardKinematics) {
  // Computed with a separate 40-line Python FK over the raw tokens (file units, Y up), see the report.
  struct Case {
    const char* path;
    const char* joint;
    int frame;
    double unit;
    double x, y, z;
  };
  const Case cases[] = {
      {"bvh/xia-style/angry_13_000.bvh", "LeftHandIndex1_end", 0, 0.0254 / 0.45, -24.5459048, 19.6759505,
       -7.11078186},
      {"bvh/parser-tests/test_mocapbank.bvh", "LeftWrist_end", 0, 0.01, -47.2390225, 82.9797165, 250.752101},
      {"bvh/parser-tests/test_mocapbank.bvh", "LeftWrist_end", 100, 0.01, -26.5706218, 79.9703914,
       250.998177},
      {"bvh/bandai-namco/dataset-1_walk_normal_001.bvh", "Toes_R", 10, 0.01, -1.33425542, 4.94879566,
       -400.772972},
      {"bvh/parser-tests/AV_8Walk_Meredith_HVHA_Rep1.bvh", "RightToeBase_end", 0, 0.0254, -18.5291132,
       3.64463491, -155.907103},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.path);
    KEYPOSE_REQUIRE_FILE(path, c.path);
    auto take = read_bvh(read_bytes(path));
    ASSERT_TRUE(take.ok());
    EXPECT_EIGEN_NEAR(joint_at(*take, c.joint, c.frame), y_up_to_z_up(c.x, c.y, c.z, c.unit), 1e-6);
  }
}

TEST(ReadBvh, YUpBecomesZUpWithTheHeadAboveTheFeet) {
  KEYPOSE_REQUIRE_FILE(path, "bvh/parser-tests/test_freebvh.bvh");
  auto take = read_bvh(read_bytes(path));
  ASSERT_TRUE(take.ok());
  for (int f = 0; f < take->frame_count(); f += 10)
    EXPECT_GT(joint_at(*take, "mixamorig:Head", f).z() - joint_at(*take, "mixamorig:LeftFoot", f).z(), 1.2)
        << f;
}

}  // namespace
}  // namespace keypose
