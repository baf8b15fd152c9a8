#include "core/io/read_skeleton_json.h"

#include <algorithm>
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

// A two-frame dance-layout file with one joint moved per frame (the other 22 at the root).
std::string dance_json(int frames, int joints = 23) {
  std::string s = "{\"length\": " + std::to_string(frames) + ", \"center\": [";
  for (int f = 0; f < frames; ++f)
    s += std::string(f ? "," : "") + "[100, 90, " + std::to_string(10 * f) + "]";
  s += "], \"skeletons\": [";
  for (int f = 0; f < frames; ++f) {
    s += f ? ",[" : "[";
    for (int j = 0; j < joints; ++j)
      s += std::string(j ? "," : "") + (j == 11 ? "[5, -88, 20]" : "[0, 0, 0]");
    s += "]";
  }
  return s + "]}";
}

TEST(ReadSkeletonJson, DanceLayoutAddsTheCentreAndTurnsCentimetresYUpIntoMetresZUp) {
  auto result = read_skeleton_json(bytes_of(dance_json(2)));
  ASSERT_TRUE(result.ok()) << result.error().message;
  const Take& take = *result;
  EXPECT_EQ(take.format, "skeleton-json");
  EXPECT_EQ(take.frame_count(), 2);
  EXPECT_EQ(take.marker_count(), 23);
  EXPECT_DOUBLE_EQ(take.fps, 25.0);
  EXPECT_TRUE(take.fps_assumed);  // the layout has no rate: said as "25 fps assumed", not "25.000000"
  EXPECT_NE(std::find(take.warnings.begin(), take.warnings.end(),
                      "skeleton JSON: no frame rate in the file; 25 fps assumed"),
            take.warnings.end());
  EXPECT_EQ(take.source_unit, "cm");
  EXPECT_EQ(take.source_up_axis, 'y');
  EXPECT_EQ(take.labels[11], "right_toe");
  EXPECT_EQ(take.labels[2], "spine");
  // right_toe = skeleton + center = (105, 2, 20 + 10 f) cm, Y up → (1.05, −(0.2 + 0.1 f), 0.02) m, Z up.
  EXPECT_EIGEN_NEAR(joint_at(take, "right_toe", 0), Eigen::Vector3d(1.05, -0.2, 0.02), kFloatTakeM);
  EXPECT_EIGEN_NEAR(joint_at(take, "right_toe", 1), Eigen::Vector3d(1.05, -0.3, 0.02), kFloatTakeM);
  EXPECT_EIGEN_NEAR(joint_at(take, "spine", 1), Eigen::Vector3d(1.0, -0.1, 0.9), kFloatTakeM);
  EXPECT_TRUE((take.valid == 1).all());
  EXPECT_DOUBLE_EQ(read_skeleton_json(bytes_of(dance_json(2)), 30)->fps, 30.0);
}

TEST(ReadSkeletonJson, KeyposeLayoutWithUnitsUpAxisAndNulls) {
  const std::string text =
      R"({"format": "keypose-joints", "fps": 120, "unit": "cm", "up": "y", "subject": "ann",
          "names": ["hips", "head"], "frames": [[0, 100, 0,  0, 170, 10], [1, 100, 0,  null, 170, 10]]})";
  auto result = read_skeleton_json(bytes_of(text));
  ASSERT_TRUE(result.ok()) << result.error().message;
  const Take& take = *result;
  EXPECT_EQ(take.format, "keypose-joints");
  EXPECT_EQ(take.subject, "ann");
  EXPECT_DOUBLE_EQ(take.fps, 120.0);
  EXPECT_FALSE(take.fps_assumed);
  EXPECT_EQ(take.labels, (std::vector<std::string>{"hips", "head"}));
  EXPECT_EQ(take.source_unit, "cm");
  EXPECT_EQ(take.source_up_axis, 'y');
  EXPECT_EIGEN_NEAR(joint_at(take, "head", 0), Eigen::Vector3d(0, -0.1, 1.7), kFloatTakeM);
  EXPECT_EIGEN_NEAR(joint_at(take, "hips", 1), Eigen::Vector3d(0.01, 0, 1.0), kFloatTakeM);
  EXPECT_EQ(take.valid(0, 1), 1);
  EXPECT_EQ(take.valid(1, 1), 0);  // null → invalid, position 0
  EXPECT_EIGEN_NEAR(joint_at(take, "head", 1), Eigen::Vector3d::Zero(), 0);
  ASSERT_FALSE(take.warnings.empty());
  EXPECT_NE(take.warnings.back().find("1 joint samples are null"), std::string::npos);

  // Metres and Z up are the defaults; without fps the default applies.
  auto plain =
      read_skeleton_json(bytes_of(R"({"format":"keypose-joints","names":["a"],"frames":[[1,2,3]]})"), 50);
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  EXPECT_DOUBLE_EQ(plain->fps, 50.0);
  EXPECT_EQ(plain->source_up_axis, 'z');
  EXPECT_EIGEN_NEAR(joint_at(*plain, "a", 0), Eigen::Vector3d(1, 2, 3), 0);
  EXPECT_EQ(read_skeleton_json(bytes_of(R"({"format":"keypose-joints","names":["a"],"frames":[[1,2,3]]})"), 0)
                .error()
                .code,
            ErrorCode::kInvalidArgument);
}

Error error_of(const std::string& text) {
  auto result = read_skeleton_json(bytes_of(text));
  EXPECT_FALSE(result.ok());
  return result.ok() ? Error{ErrorCode::kInvalidArgument, ""} : result.error();
}

TEST(ReadSkeletonJson, BadInputIsRefusedWithThePlace) {
  EXPECT_EQ(error_of("").code, ErrorCode::kEmptyInput);
  EXPECT_EQ(error_of("{\"length\": 3, \"center\": [[1,2,").message,
            "skeleton JSON: not valid JSON");  // truncated
  EXPECT_EQ(error_of("[1, 2]").code, ErrorCode::kUnsupportedFormat);
  EXPECT_EQ(error_of("{\"a\": 1}").code, ErrorCode::kUnsupportedFormat);
  EXPECT_EQ(error_of(R"({"format": "other"})").code, ErrorCode::kUnsupportedFormat);
  std::string text = dance_json(2, 22);
  EXPECT_EQ(error_of(text).message, "skeleton JSON: skeletons[0] has 22 joints, expected 23");
  text = dance_json(2);
  text.replace(text.rfind("[5, -88, 20]"), 12, "[5, -88]");
  EXPECT_EQ(error_of(text).message, "skeleton JSON: skeletons[1][11] has 2 numbers, expected 3");
  text = dance_json(2);
  text.replace(text.rfind("[5, -88, 20]"), 12, "[5, \"x\", 20]");
  EXPECT_EQ(error_of(text).message, "skeleton JSON: skeletons[1][11][1] is string, expected a number");
  text = dance_json(2);
  text.replace(text.find("[100, 90, 10]"), 13, "[100, 90]");
  EXPECT_EQ(error_of(text).message, "skeleton JSON: center[1] must be 3 numbers");
  EXPECT_EQ(error_of(R"({"center": [], "skeletons": []})").code, ErrorCode::kEmptyInput);
  EXPECT_EQ(error_of(R"({"format":"keypose-joints","fps":30,"names":["a","b"],"frames":[[1,2,3]]})").message,
            "skeleton JSON: frames[0] has 3 values, expected 6 (3 per name)");
  EXPECT_EQ(error_of(R"({"format":"keypose-joints","fps":30,"unit":"ft","names":["a"],"frames":[[1,2,3]]})")
                .message,
            "skeleton JSON: unit must be \"m\", \"cm\", \"mm\" or \"in\"");
  EXPECT_EQ(error_of(R"({"format":"keypose-joints","fps":-1,"names":["a"],"frames":[[1,2,3]]})").message,
            "skeleton JSON: fps must be positive");
  EXPECT_EQ(error_of(R"({"format":"keypose-joints","fps":30,"names":[],"frames":[]})").code,
            ErrorCode::kEmptyInput);
  EXPECT_EQ(error_of(R"({"format":"keypose-joints","fps":30,"names":["a"],"frames":[[1,2,1e999]]})").code,
            ErrorCode::kMalformedFile);
}

// ---- Real files: Dance with Melody
// --------------------------------------------------------------------------------

struct DanceFile {
  const char* dir;
  int frames;
};

const DanceFile kDances[] = {{"DANCE_C_2", 1890},  {"DANCE_C_4", 1892}, {"DANCE_C_6", 1889},
                             {"DANCE_C_7", 2082},  {"DANCE_C_8", 1271}, {"DANCE_R_2", 2312},
                             {"DANCE_R_3", 2236},  {"DANCE_R_4", 2819}, {"DANCE_R_5", 2816},
                             {"DANCE_T_5", 2504},  {"DANCE_W_1", 1430}, {"DANCE_W_11", 1429},
                             {"DANCE_W_14", 1225}, {"DANCE_W_3", 1634}, {"DANCE_W_5", 1272}};

TEST(ReadSkeletonJson, EveryDanceReadsStandingOnTheFloorWithSteadyShanks) {
  for (const DanceFile& dance : kDances) {
    SCOPED_TRACE(dance.dir);
    KEYPOSE_REQUIRE_FILE(path, std::string("dance-with-melody/") + dance.dir + "/skeletons.json");
    auto result = read_skeleton_json(read_bytes(path));
    ASSERT_TRUE(result.ok()) << result.error().message;
    const Take& take = *result;
    EXPECT_EQ(take.frame_count(), dance.frames);
    EXPECT_EQ(take.marker_count(), 23);
    EXPECT_DOUBLE_EQ(take.fps, 25.0);
    EXPECT_TRUE(take.positions.allFinite());
    double lowest = INFINITY;
    std::vector<double> heights, shank;
    for (int f = 0; f < take.frame_count(); ++f) {
      const double feet = std::min({joint_at(take, "left_toe", f).z(), joint_at(take, "right_toe", f).z(),
                                    joint_at(take, "left_heel", f).z(), joint_at(take, "right_heel", f).z()});
      lowest = std::min(lowest, feet);
      heights.push_back(0.5 * (joint_at(take, "head_left", f).z() + joint_at(take, "head_right", f).z()) -
                        feet);
      shank.push_back((joint_at(take, "right_knee", f) - joint_at(take, "right_ankle", f)).norm());
    }
    // The floor is near 0 in these files (the lowest foot point over a take lies between −10 and +7 cm).
    EXPECT_NEAR(lowest, 0.0, 0.2);
    // Head points (ear level) 1.4–1.9 m above the feet in the median frame.
    std::sort(heights.begin(), heights.end());
    EXPECT_GT(heights[heights.size() / 2], 1.4);
    EXPECT_LT(heights[heights.size() / 2], 1.9);
    // An estimated skeleton: the shank varies by a centimetre or two, not more (a mis-assigned joint would).
    double mean = 0, var = 0;
    for (double s : shank) mean += s / shank.size();
    for (double s : shank) var += (s - mean) * (s - mean) / shank.size();
    EXPECT_GT(mean, 0.3);
    EXPECT_LT(mean, 0.45);
    EXPECT_LT(std::sqrt(var), 0.02);
  }
}

TEST(ReadSkeletonJson, FrameZeroIsSkeletonPlusCenterConverted) {
  KEYPOSE_REQUIRE_FILE(path, "dance-with-melody/DANCE_C_2/skeletons.json");
  auto take = read_skeleton_json(read_bytes(path));
  ASSERT_TRUE(take.ok());
  // skeletons[0][2] = (-3.2464395662633194, 22.00888467183934, -4.204083400819371),
  // center[0] = (114.51266881431019, 95.15298666605129, 95.92872939691313), in cm, Y up.
  const Eigen::Vector3d file(-3.2464395662633194 + 114.51266881431019, 22.00888467183934 + 95.15298666605129,
                             -4.204083400819371 + 95.92872939691313);
  const Eigen::Vector3d expected = Eigen::Vector3d(file.x(), -file.z(), file.y()) * 0.01;
  EXPECT_EIGEN_NEAR(joint_at(*take, "spine", 0), expected, kFloatTakeM);
}

}  // namespace
}  // namespace keypose
