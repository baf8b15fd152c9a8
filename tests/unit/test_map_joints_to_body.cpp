#include "core/body/map_joints_to_body.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/body/body_frame.h"
#include "core/body/body_model.h"
#include "core/io/read_asf_amc.h"
#include "core/io/read_bvh.h"
#include "core/io/read_skeleton_json.h"
#include "support/test_data.h"

namespace keypose {
namespace {

using testing::read_bytes;

Eigen::Vector3d marker_at(const BodyMotion& motion, const char* name, Eigen::Index frame) {
  const int m = body_model().index_of(name);
  EXPECT_GE(m, 0) << name;
  return motion.positions.block<1, 3>(frame, 3 * m).transpose().cast<double>();
}

// A standing skeleton in metres, Z up, facing +Y (so the performer's right is +X), in BVH-style names.
Take standing_skeleton(const std::vector<std::string>& names_override = {}) {
  struct J {
    const char* name;
    double x, y, z;
  };
  const std::vector<J> joints = {{"Hips", 0, 0, 0.95},
                                 {"LeftUpLeg", -0.09, 0, 0.92},
                                 {"RightUpLeg", 0.09, 0, 0.92},
                                 {"LeftLeg", -0.09, 0, 0.50},
                                 {"RightLeg", 0.09, 0, 0.50},
                                 {"LeftFoot", -0.09, 0, 0.08},
                                 {"RightFoot", 0.09, 0, 0.08},
                                 {"LeftToeBase", -0.09, 0.14, 0.02},
                                 {"RightToeBase", 0.09, 0.14, 0.02},
                                 {"Neck", 0, 0, 1.45},
                                 {"Head", 0, 0, 1.57},
                                 {"Head_end", 0, 0, 1.75},
                                 {"LeftArm", -0.18, 0, 1.40},
                                 {"RightArm", 0.18, 0, 1.40},
                                 {"LeftForeArm", -0.18, 0, 1.12},
                                 {"RightForeArm", 0.18, 0, 1.12},
                                 {"LeftHand", -0.18, 0, 0.86},
                                 {"RightHand", 0.18, 0, 0.86},
                                 {"LeftHand_end", -0.18, 0, 0.76},
                                 {"RightHand_end", 0.18, 0, 0.76}};
  Take take;
  take.fps = 50;
  take.format = "bvh";
  take.positions.resize(2, 3 * static_cast<Eigen::Index>(joints.size()));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    take.labels.push_back(names_override.empty() ? joints[j].name : names_override[j]);
    for (int f = 0; f < 2; ++f)  // frame 1: the same pose moved 1 m along X
      take.positions.block<1, 3>(f, 3 * static_cast<Eigen::Index>(j)) << joints[j].x + f, joints[j].y,
          joints[j].z;
  }
  take.valid = ValidityRX::Ones(2, static_cast<Eigen::Index>(joints.size()));
  return take;
}

TEST(MapJointsToBody, PlacesVirtualMarkersAtAndAroundTheJoints) {
  auto result = map_joints_to_body(standing_skeleton());
  ASSERT_TRUE(result.ok()) << result.error().message;
  const BodyMotion& body = *result;
  ASSERT_EQ(body.positions.rows(), 2);
  ASSERT_EQ(body.positions.cols(), 3 * kBodyMarkerCount);
  EXPECT_DOUBLE_EQ(body.fps, 50.0);
  EXPECT_TRUE((body.synthesized == 1).all());
  EXPECT_TRUE((body.found == 1).all());
  ASSERT_FALSE(body.warnings.empty());
  EXPECT_NE(body.warnings[0].find("virtual"), std::string::npos);
  // Joints carried over as they are.
  EXPECT_EIGEN_NEAR(marker_at(body, "RKNE", 0), Eigen::Vector3d(0.09, 0, 0.50), kFloatTakeM);
  EXPECT_EIGEN_NEAR(marker_at(body, "LANK", 0), Eigen::Vector3d(-0.09, 0, 0.08), kFloatTakeM);
  EXPECT_EIGEN_NEAR(marker_at(body, "LELB", 0), Eigen::Vector3d(-0.18, 0, 1.12), kFloatTakeM);
  EXPECT_EIGEN_NEAR(marker_at(body, "RTOE", 0), Eigen::Vector3d(0.09, 0.14, 0.02), kFloatTakeM);
  // Offsets in the pelvis frame (hips at (0, 0, 0.92), x right, y forwards, z up).
  EXPECT_EIGEN_NEAR(marker_at(body, "LFWT", 0), Eigen::Vector3d(-0.12, 0.07, 1.00), kFloatTakeM);
  EXPECT_EIGEN_NEAR(marker_at(body, "RBWT", 0), Eigen::Vector3d(0.08, -0.12, 1.02), kFloatTakeM);
  EXPECT_EIGEN_NEAR(marker_at(body, "RSHO", 0), Eigen::Vector3d(0.18, 0, 1.44), kFloatTakeM);
  EXPECT_EIGEN_NEAR(marker_at(body, "C7", 0), Eigen::Vector3d(0, -0.07, 1.47), kFloatTakeM);
  EXPECT_EIGEN_NEAR(marker_at(body, "CLAV", 0), Eigen::Vector3d(0, 0.07, 1.42), kFloatTakeM);
  EXPECT_EIGEN_NEAR(marker_at(body, "RFHD", 0), Eigen::Vector3d(0.06, 0.09, 1.66), kFloatTakeM);
  // Wrist markers either side across the forearm (the thumb forwards), the finger down the hand.
  EXPECT_EIGEN_NEAR(marker_at(body, "RWRA", 0), Eigen::Vector3d(0.18, 0.03, 0.86), kFloatTakeM);
  EXPECT_EIGEN_NEAR(marker_at(body, "RWRB", 0), Eigen::Vector3d(0.18, -0.03, 0.86), kFloatTakeM);
  EXPECT_EIGEN_NEAR(marker_at(body, "LFIN", 0), Eigen::Vector3d(-0.18, 0, 0.78), kFloatTakeM);
  // Heel behind the ankle, MT5 outside the toe line.
  EXPECT_LT(marker_at(body, "LHEE", 0).y(), -0.05);
  EXPECT_GT(marker_at(body, "RMT5", 0).x(), 0.09 + 0.04);
  EXPECT_LT(marker_at(body, "LMT5", 0).x(), -0.09 - 0.04);
  EXPECT_LT(marker_at(body, "LTHI", 0).x(), -0.09 - 0.05);
  // Translation moves every marker along.
  for (int m = 0; m < kBodyMarkerCount; ++m) {
    const Eigen::Vector3d shift =
        (body.positions.block<1, 3>(1, 3 * m) - body.positions.block<1, 3>(0, 3 * m)).cast<double>();
    EXPECT_EIGEN_NEAR(shift, Eigen::Vector3d(1, 0, 0), kFloatTakeM);
  }
  // The body frame of these markers: RSHO to the right (+x), STRN in front of T10.
  const MatrixRX local = to_body_frame(body.positions, body_frames(body.positions));
  EXPECT_GT(local(0, 3 * body_model().index_of("RSHO")), 0.1);
  EXPECT_LT(local(0, 3 * body_model().index_of("LSHO")), -0.1);
}

TEST(MapJointsToBody, UnknownOrIncompleteJointSetsAreRefused) {
  Take take = standing_skeleton();
  for (std::size_t j = 0; j < take.labels.size(); ++j) take.labels[j] = "joint" + std::to_string(j);
  auto unknown = map_joints_to_body(take);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kUnsupportedFormat);
  EXPECT_EQ(
      unknown.error().message,
      "no body joints recognised among: joint0, joint1, joint2, joint3, joint4, joint5, joint6, joint7, ... "
      "(20 joints)");
  take = standing_skeleton();
  take.labels[3] = "LeftKneeCap";  // LeftLeg renamed
  auto partial = map_joints_to_body(take);
  ASSERT_FALSE(partial.ok());
  EXPECT_EQ(partial.error().code, ErrorCode::kUnsupportedFormat);
  // Without a hierarchy to fall back on, the message names the part and how to give it.
  EXPECT_EQ(partial.error().message.rfind("joint set partly recognised", 0), 0u) << partial.error().message;
  EXPECT_NE(partial.error().message.find("no left knee found by name or hierarchy"), std::string::npos);
  EXPECT_NE(partial.error().message.find("--mapping"), std::string::npos);
  Take empty;
  EXPECT_EQ(map_joints_to_body(empty).error().code, ErrorCode::kEmptyInput);
}

TEST(MapJointsToBody, MissingToesAndHeadAreStoodInForAndNotMarkedFound) {
  Take take = standing_skeleton();
  // Rename the toes and head joints so they are not recognised.
  for (auto& l : take.labels)
    if (l == "LeftToeBase" || l == "Head" || l == "Head_end") l = "x_" + l;
  auto result = map_joints_to_body(take);
  ASSERT_TRUE(result.ok()) << result.error().message;
  const BodyModel& model = body_model();
  for (const char* n : {"LTOE", "LMT5", "LHEE", "LFHD", "RBHD"})
    EXPECT_EQ(result->found(0, model.index_of(n)), 0) << n;
  for (const char* n : {"RTOE", "RANK", "C7", "LWRA"}) EXPECT_EQ(result->found(0, model.index_of(n)), 1) << n;
  EXPECT_TRUE((result->synthesized == 1).all());
  // The stand-in toe: 0.13 m ahead of and 0.05 m below the ankle.
  EXPECT_EIGEN_NEAR(marker_at(*result, "LTOE", 0), Eigen::Vector3d(-0.09, 0.13, 0.03), kFloatTakeM);
}

TEST(MapJointsToBody, FramesWithInvalidJointsAreInterpolated) {
  // Three frames moving 1 m along X each; the middle one loses its left knee.
  Take two = standing_skeleton();
  Take take = two;
  take.positions.resize(3, two.positions.cols());
  take.positions.row(0) = two.positions.row(0);
  take.positions.row(1) = two.positions.row(1);
  take.positions.row(2) = two.positions.row(1);
  for (Eigen::Index j = 0; j < take.positions.cols(); j += 3) take.positions(2, j) += 1;
  take.valid = ValidityRX::Ones(3, two.valid.cols());
  take.valid(1, 3) = 0;
  take.positions.block<1, 3>(1, 9).setConstant(1e6);  // garbage under an invalid sample
  auto result = map_joints_to_body(take);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->positions.allFinite());
  EXPECT_NEAR(result->filled_share, 1.0 / 3.0, 1e-12);
  EXPECT_EIGEN_NEAR(marker_at(*result, "LKNE", 1), Eigen::Vector3d(0.91, 0, 0.50), kFloatTakeM);
  EXPECT_NE(result->warnings.back().find("1 frames have an invalid body joint"), std::string::npos);
  take.valid.setZero();
  EXPECT_EQ(map_joints_to_body(take).error().code, ErrorCode::kNotEnoughData);
}

TEST(MapJointsToBody, AMirroredSkeletonPutsTheToesBehindTheBodyFrame) {
  // What the real-file checks below rely on: swapping left and right (a mirror image) turns the body frame's
  // front backwards, so the toes (which really point +Y) land behind the ankles in that frame.
  Take take = standing_skeleton();
  for (Eigen::Index j = 0; j < take.positions.cols(); j += 3) take.positions.col(j) *= -1;
  auto body = map_joints_to_body(take);
  ASSERT_TRUE(body.ok());
  const MatrixRX local = to_body_frame(body->positions, body_frames(body->positions));
  const int toe = body_model().index_of("LTOE"), ankle = body_model().index_of("LANK");
  EXPECT_LT(local(0, 3 * toe + 1) - local(0, 3 * ankle + 1), -0.1);
  auto upright = map_joints_to_body(standing_skeleton());
  const MatrixRX upright_local = to_body_frame(upright->positions, body_frames(upright->positions));
  EXPECT_GT(upright_local(0, 3 * toe + 1) - upright_local(0, 3 * ankle + 1), 0.1);
}

TEST(MapJointsToBody, NamesTheJointSets) {
  EXPECT_EQ(joint_set_name(standing_skeleton().labels), "CMU/Mixamo-style BVH");
  EXPECT_EQ(joint_set_name(dance_skeleton_joint_names()), "23-joint dance skeleton");
  EXPECT_EQ(joint_set_name({"a", "b"}), "");
}

// ---- Every real skeleton file
// ----------------------------------------------------------------------------------

// Checks on a mapped real take: plausible height, feet on the floor, left and right the right way round.
void check_real_body(const BodyMotion& body, const std::string& family_hint, bool floor_at_zero) {
  ASSERT_TRUE(body.positions.allFinite());
  const BodyModel& model = body_model();
  const MatrixRX local = to_body_frame(body.positions, body_frames(body.positions));
  auto idx = [&](const char* n) { return model.index_of(n); };
  std::vector<double> heights, rsho_x, lsho_x, front, up;
  double lowest = INFINITY;
  for (Eigen::Index t = 0; t < body.positions.rows(); ++t) {
    double head = -INFINITY, feet = INFINITY;
    for (const char* n : {"LFHD", "RFHD", "LBHD", "RBHD"})
      head = std::max(head, double{body.positions(t, 3 * idx(n) + 2)});
    for (const char* n : {"LHEE", "RHEE", "LTOE", "RTOE", "LMT5", "RMT5", "LANK", "RANK"})
      feet = std::min(feet, double{body.positions(t, 3 * idx(n) + 2)});
    heights.push_back(head - feet);
    lowest = std::min(lowest, feet);
    rsho_x.push_back(local(t, 3 * idx("RSHO")));
    lsho_x.push_back(local(t, 3 * idx("LSHO")));
    // The toes ahead of the ankles: independent of the joint names, so a mirrored skeleton (left and right
    // swapped, which flips the body frame's Y built from the left→right hip axis) would put them behind.
    front.push_back(0.5 * (local(t, 3 * idx("LTOE") + 1) - local(t, 3 * idx("LANK") + 1) +
                           local(t, 3 * idx("RTOE") + 1) - local(t, 3 * idx("RANK") + 1)));
    up.push_back(local(t, 3 * idx("LFHD") + 2));
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  SCOPED_TRACE(family_hint);
  // Stature: head markers to the lowest foot marker plus the forehead-to-crown 0.09 m of the model's rest
  // pose (LFHD at 1.66 m for a 1.75 m person), at the 90th percentile of frames (some takes crouch or sit for
  // long stretches: the MocapBank clip spends a third of its frames squatting): a standing adult, 1.4–2.0 m.
  std::sort(heights.begin(), heights.end());
  const double stature = heights[heights.size() * 9 / 10] + 0.09;
  EXPECT_GT(stature, 1.4);
  EXPECT_LT(stature, 2.0);
  if (floor_at_zero) {
    EXPECT_NEAR(lowest, 0.0, 0.2);
  }
  // Left and right not swapped: in the body frame (x = the performer's right) RSHO is right, LSHO left, and
  // the frame's front agrees with the feet.
  EXPECT_GT(median(rsho_x), 0.08);
  EXPECT_LT(median(lsho_x), -0.08);
  EXPECT_GT(median(front), 0.03) << "toes ahead of the ankles by " << median(front);
  EXPECT_GT(median(up), 0.4);  // the head above the waist
}

TEST(MapJointsToBody, EveryBvhFileMapsToAPlausibleBody) {
  const char* files[] = {"bvh/bandai-namco/dataset-1_dance-short_normal_001.bvh",
                         "bvh/bandai-namco/dataset-1_walk_feminine_001.bvh",
                         "bvh/bandai-namco/dataset-1_walk_happy_001.bvh",
                         "bvh/bandai-namco/dataset-1_walk_normal_001.bvh",
                         "bvh/bandai-namco/dataset-1_walk_tired_001.bvh",
                         "bvh/bandai-namco/dataset-2_walk_active_001.bvh",
                         "bvh/bandai-namco/dataset-2_walk_normal_001.bvh",
                         "bvh/xia-style/angry_13_000.bvh",
                         "bvh/xia-style/depressed_13_000.bvh",
                         "bvh/xia-style/old_13_000.bvh",
                         "bvh/xia-style/neutral_01_000.bvh",
                         "bvh/xia-style/sexy_01_000.bvh",
                         "bvh/xia-style/strutting_01_000.bvh",
                         "bvh/parser-tests/test_freebvh.bvh",
                         "bvh/parser-tests/test_mocapbank.bvh",
                         "bvh/parser-tests/AV_8Walk_Meredith_HVHA_Rep1.bvh"};
  for (const char* file : files) {
    SCOPED_TRACE(file);
    KEYPOSE_REQUIRE_FILE(path, file);
    auto take = read_bvh(read_bytes(path));
    ASSERT_TRUE(take.ok()) << take.error().message;
    auto body = map_joints_to_body(*take);
    ASSERT_TRUE(body.ok()) << body.error().message;
    EXPECT_EQ(body->positions.rows(), take->frame_count());
    EXPECT_DOUBLE_EQ(body->fps, take->fps);
    const std::string family = joint_set_name(take->labels);
    const std::string path_s = file;
    if (path_s.find("bandai") != std::string::npos) EXPECT_EQ(family, "Bandai-Namco");
    EXPECT_FALSE(family.empty()) << path_s;
    check_real_body(*body, family, true);
  }
}

TEST(MapJointsToBody, EveryCmuTakeMapsToAPlausibleBody) {
  const std::pair<const char*, const char*> files[] = {
      {"cmu-amc/05.asf", "cmu-amc/05_02.amc"}, {"cmu-amc/05.asf", "cmu-amc/05_03.amc"},
      {"cmu-amc/05.asf", "cmu-amc/05_06.amc"}, {"cmu-amc/05.asf", "cmu-amc/05_08.amc"},
      {"cmu-amc/05.asf", "cmu-amc/05_09.amc"}, {"cmu-amc/05.asf", "cmu-amc/05_10.amc"},
      {"cmu-amc/05.asf", "cmu-amc/05_11.amc"}, {"cmu-amc/05.asf", "cmu-amc/05_13.amc"},
      {"cmu-amc/05.asf", "cmu-amc/05_20.amc"}, {"cmu-amc/60.asf", "cmu-amc/60_12.amc"},
      {"cmu-amc/61.asf", "cmu-amc/61_12.amc"}};
  for (const auto& [asf_file, amc_file] : files) {
    SCOPED_TRACE(amc_file);
    KEYPOSE_REQUIRE_FILE(asf, asf_file);
    KEYPOSE_REQUIRE_FILE(amc, amc_file);
    auto take = read_asf_amc(read_bytes(asf), read_bytes(amc));
    ASSERT_TRUE(take.ok()) << take.error().message;
    EXPECT_EQ(joint_set_name(take->labels), "CMU ASF");
    auto body = map_joints_to_body(*take);
    ASSERT_TRUE(body.ok()) << body.error().message;
    EXPECT_TRUE((body->found == 1).all());
    check_real_body(*body, "CMU ASF", true);
  }
}

TEST(MapJointsToBody, EveryDanceSkeletonMapsToAPlausibleBody) {
  const char* dances[] = {"DANCE_C_2", "DANCE_C_4",  "DANCE_C_6",  "DANCE_C_7", "DANCE_C_8",
                          "DANCE_R_2", "DANCE_R_3",  "DANCE_R_4",  "DANCE_R_5", "DANCE_T_5",
                          "DANCE_W_1", "DANCE_W_11", "DANCE_W_14", "DANCE_W_3", "DANCE_W_5"};
  for (const char* dance : dances) {
    SCOPED_TRACE(dance);
    KEYPOSE_REQUIRE_FILE(path, std::string("dance-with-melody/") + dance + "/skeletons.json");
    auto take = read_skeleton_json(read_bytes(path));
    ASSERT_TRUE(take.ok()) << take.error().message;
    auto body = map_joints_to_body(*take);
    ASSERT_TRUE(body.ok()) << body.error().message;
    EXPECT_TRUE((body->found == 1).all());
    check_real_body(*body, "23-joint", true);
  }
}

}  // namespace
}  // namespace keypose
