// The humanoid mapper on small generated BVH headers of each rig convention: every limb keypoint lands on
// the joint that plays its role, whatever the names; the hierarchy alone maps scrambled names.
#include "core/body/map_humanoid_joints.h"

#include <map>
#include <string>

#include <gtest/gtest.h>

#include "core/body/body_model.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/read_bvh.h"
#include "support/humanoid_bvh_for_tests.h"

namespace keypose {
namespace {

using Names = std::map<std::string, std::string>;

// The role each essential keypoint must map to.
const std::map<int, std::string> kExpectedRoles = {
    {kLHip, "l_thigh"},     {kRHip, "r_thigh"},     {kLKnee, "l_shin"},         {kRKnee, "r_shin"},
    {kLAnkle, "l_foot"},    {kRAnkle, "r_foot"},    {kLShoulder, "l_upperarm"}, {kRShoulder, "r_upperarm"},
    {kLElbow, "l_forearm"}, {kRElbow, "r_forearm"}, {kLWrist, "l_hand"},        {kRWrist, "r_hand"},
    {kLToe, "l_toe"},       {kRToe, "r_toe"},
};

Take read(const Names& names, double scale = 1) {
  const std::string text = testing::humanoid_bvh(names, scale);
  auto take = read_bvh(ByteView(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  EXPECT_TRUE(take.ok()) << (take.ok() ? "" : take.error().message);
  return take.ok() ? *take : Take{};
}

JointMapping map(const Take& take, const std::vector<std::pair<std::string, std::string>>& overrides = {}) {
  return map_humanoid_joints(take.labels, take.parents, take.positions.topRows(1).cast<double>(), overrides);
}

void expect_roles(const Names& names, const char* convention) {
  const Take take = read(names);
  const JointMapping m = map(take);
  for (const auto& [k, role] : kExpectedRoles) {
    if (!names.count(role)) continue;
    ASSERT_GE(m.column[k], 0) << convention << ": no " << keypoint_name(k);
    EXPECT_EQ(take.labels[m.column[k]], names.at(role)) << convention << ": " << keypoint_name(k);
  }
}

// Names for every role from a pattern per role kind: {side} is replaced by the side word.
Names sided(const std::map<std::string, std::string>& central, const std::map<std::string, std::string>& limb,
            const std::string& left, const std::string& right) {
  Names n = central;
  for (const auto& [role, pattern] : limb)
    for (const auto& [side, word] : {std::pair<std::string, std::string>{"l_", left}, {"r_", right}}) {
      std::string name = pattern;
      name.replace(name.find("{s}"), 3, word);
      n[side + role] = name;
    }
  return n;
}

const std::map<std::string, std::string> kCentral = {{"pelvis", "Hips"}, {"spine", "Spine"},
                                                     {"chest", "Chest"}, {"neck", "Neck"},
                                                     {"head", "Head"},   {"head_end", "x"}};

TEST(MapHumanoidJoints, MixamoPrefixedNamesMapEveryLimb) {
  Names central;
  for (const auto& [r, n] : kCentral) central[r] = "mixamorig7:" + n;
  expect_roles(sided(central,
                     {{"clav", "mixamorig7:{s}Shoulder"},
                      {"upperarm", "mixamorig7:{s}Arm"},
                      {"forearm", "mixamorig7:{s}ForeArm"},
                      {"hand", "mixamorig7:{s}Hand"},
                      {"thigh", "mixamorig7:{s}UpLeg"},
                      {"shin", "mixamorig7:{s}Leg"},
                      {"foot", "mixamorig7:{s}Foot"},
                      {"toe", "mixamorig7:{s}ToeBase"}},
                     "Left", "Right"),
               "Mixamo");
}

TEST(MapHumanoidJoints, DazPoserGluedSideLettersMapEveryLimb) {
  expect_roles(
      sided({{"pelvis", "hip"}, {"spine", "abdomen"}, {"chest", "chest"}, {"neck", "neck"}, {"head", "head"}},
            {{"clav", "{s}Collar"},
             {"upperarm", "{s}Shldr"},
             {"forearm", "{s}ForeArm"},
             {"hand", "{s}Hand"},
             {"thigh", "{s}Thigh"},
             {"shin", "{s}Shin"},
             {"foot", "{s}Foot"}},
            "l", "r"),
      "DAZ");
}

TEST(MapHumanoidJoints, MakeHumanSideSuffixesMapEveryLimb) {
  expect_roles(
      sided(
          {{"pelvis", "Hips"}, {"spine", "Spine1"}, {"chest", "Spine3"}, {"neck", "Neck"}, {"head", "Head"}},
          {{"clav", "Clavicle{s}"},
           {"upperarm", "UpArm{s}"},
           {"forearm", "LoArm{s}"},
           {"hand", "Hand{s}"},
           {"thigh", "UpLeg{s}"},
           {"shin", "LoLeg{s}"},
           {"foot", "Foot{s}"},
           {"toe", "Toe{s}"}},
          "_L", "_R"),
      "MakeHuman");
}

TEST(MapHumanoidJoints, UnityHumanoidShoulderIsTheClavicle) {
  expect_roles(sided(kCentral,
                     {{"clav", "{s}Shoulder"},
                      {"upperarm", "{s}UpperArm"},
                      {"forearm", "{s}LowerArm"},
                      {"hand", "{s}Hand"},
                      {"thigh", "{s}UpperLeg"},
                      {"shin", "{s}LowerLeg"},
                      {"foot", "{s}Foot"},
                      {"toe", "{s}Toes"}},
                     "Left", "Right"),
               "Unity");
}

TEST(MapHumanoidJoints, XsensShoulderUnderACollarIsTheUpperArm) {
  expect_roles(
      sided({{"pelvis", "Hips"}, {"spine", "Chest"}, {"chest", "Chest4"}, {"neck", "Neck"}, {"head", "Head"}},
            {{"clav", "{s}Collar"},
             {"upperarm", "{s}Shoulder"},
             {"forearm", "{s}Elbow"},
             {"hand", "{s}Wrist"},
             {"thigh", "{s}Hip"},
             {"shin", "{s}Knee"},
             {"foot", "{s}Ankle"},
             {"toe", "{s}Toe"}},
            "Left", "Right"),
      "Xsens");
}

TEST(MapHumanoidJoints, ZedUpperCaseWithoutHeadMapsEveryLimb) {
  const Names names =
      sided({{"pelvis", "PELVIS"}, {"spine", "SPINE1"}, {"chest", "SPINE3"}, {"neck", "NECK"}},
            {{"clav", "{s}CLAVICLE"},
             {"upperarm", "{s}SHOULDER"},
             {"forearm", "{s}ELBOW"},
             {"hand", "{s}WRIST"},
             {"thigh", "{s}HIP"},
             {"shin", "{s}KNEE"},
             {"foot", "{s}ANKLE"},
             {"toe", "{s}BIGTOE"}},
            "LEFT", "RIGHT");
  expect_roles(names, "ZED");
  EXPECT_EQ(map(read(names)).column[kHead], -1);
}

TEST(MapHumanoidJoints, UnrealReallusionBipedRigifyAndMayaSuffixesMapEveryLimb) {
  expect_roles(sided({{"pelvis", "pelvis"},
                      {"spine", "spine_01"},
                      {"chest", "spine_03"},
                      {"neck", "neck_01"},
                      {"head", "head"}},
                     {{"clav", "clavicle{s}"},
                      {"upperarm", "upperarm{s}"},
                      {"forearm", "lowerarm{s}"},
                      {"hand", "hand{s}"},
                      {"thigh", "thigh{s}"},
                      {"shin", "calf{s}"},
                      {"foot", "foot{s}"},
                      {"toe", "ball{s}"}},
                     "_l", "_r"),
               "Unreal");
  expect_roles(sided({{"pelvis", "CC_Base_Hip"},
                      {"spine", "CC_Base_Waist"},
                      {"chest", "CC_Base_Spine02"},
                      {"neck", "CC_Base_NeckTwist01"},
                      {"head", "CC_Base_Head"}},
                     {{"clav", "CC_Base_{s}_Clavicle"},
                      {"upperarm", "CC_Base_{s}_Upperarm"},
                      {"forearm", "CC_Base_{s}_Forearm"},
                      {"hand", "CC_Base_{s}_Hand"},
                      {"thigh", "CC_Base_{s}_Thigh"},
                      {"shin", "CC_Base_{s}_Calf"},
                      {"foot", "CC_Base_{s}_Foot"},
                      {"toe", "CC_Base_{s}_ToeBase"}},
                     "L", "R"),
               "Reallusion");
  expect_roles(sided({{"pelvis", "Bip01 Pelvis"},
                      {"spine", "Bip01 Spine"},
                      {"chest", "Bip01 Spine2"},
                      {"neck", "Bip01 Neck"},
                      {"head", "Bip01 Head"}},
                     {{"clav", "Bip01 {s} Clavicle"},
                      {"upperarm", "Bip01 {s} UpperArm"},
                      {"forearm", "Bip01 {s} Forearm"},
                      {"hand", "Bip01 {s} Hand"},
                      {"thigh", "Bip01 {s} Thigh"},
                      {"shin", "Bip01 {s} Calf"},
                      {"foot", "Bip01 {s} Foot"},
                      {"toe", "Bip01 {s} Toe0"}},
                     "L", "R"),
               "Biped");
  expect_roles(sided({{"pelvis", "DEF-hips"},
                      {"spine", "DEF-spine"},
                      {"chest", "DEF-chest"},
                      {"neck", "DEF-neck"},
                      {"head", "DEF-head"}},
                     {{"clav", "DEF-shoulder{s}"},
                      {"upperarm", "DEF-upper_arm{s}"},
                      {"forearm", "DEF-forearm{s}"},
                      {"hand", "DEF-hand{s}"},
                      {"thigh", "DEF-thigh{s}"},
                      {"shin", "DEF-shin{s}"},
                      {"foot", "DEF-foot{s}"},
                      {"toe", "DEF-toe{s}"}},
                     ".L", ".R"),
               "Rigify");
  expect_roles(sided({{"pelvis", "hips_JNT"},
                      {"spine", "spine_JNT"},
                      {"chest", "spine2_JNT"},
                      {"neck", "neck_JNT"},
                      {"head", "head_JNT"}},
                     {{"clav", "{s}_shoulder_JNT"},
                      {"upperarm", "{s}_arm_JNT"},
                      {"forearm", "{s}_forearm_JNT"},
                      {"hand", "{s}_hand_JNT"},
                      {"thigh", "{s}_upleg_JNT"},
                      {"shin", "{s}_leg_JNT"},
                      {"foot", "{s}_foot_JNT"},
                      {"toe", "{s}_toebase_JNT"}},
                     "l", "r"),
               "Maya _JNT");
}

TEST(MapHumanoidJoints, ScrambledNamesAreMappedByTheHierarchyWithSidesFromTheToes) {
  Names names;
  int i = 0;
  for (const auto& r : testing::humanoid_roles()) names[r.role] = "bone" + std::to_string(37 * i++ % 101);
  const Take take = read(names);
  const JointMapping m = map(take);
  for (const auto& [k, role] : kExpectedRoles) {
    ASSERT_GE(m.column[k], 0) << keypoint_name(k);
    EXPECT_EQ(take.labels[m.column[k]], names.at(role)) << keypoint_name(k);
    EXPECT_LE(m.confidence[k], 0.5) << keypoint_name(k);
  }
  EXPECT_EQ(take.labels[m.column[kNeck]], names.at("neck"));
  EXPECT_EQ(take.labels[m.column[kHead]], names.at("head"));
}

TEST(MapHumanoidJoints, OneJointRenamedBeyondRecognitionIsFoundByTheHierarchy) {
  Names names = sided(kCentral,
                      {{"clav", "{s}Shoulder"},
                       {"upperarm", "{s}Arm"},
                       {"forearm", "{s}ForeArm"},
                       {"hand", "{s}Hand"},
                       {"thigh", "{s}UpLeg"},
                       {"shin", "{s}Leg"},
                       {"foot", "{s}Foot"},
                       {"toe", "{s}ToeBase"}},
                      "Left", "Right");
  names["l_forearm"] = "qx_17";
  const Take take = read(names);
  const JointMapping m = map(take);
  ASSERT_GE(m.column[kLElbow], 0);
  EXPECT_EQ(take.labels[m.column[kLElbow]], "qx_17");
  EXPECT_LT(m.confidence[kLElbow], 1);
  EXPECT_EQ(take.labels[m.column[kRElbow]], "RightForeArm");
  EXPECT_DOUBLE_EQ(m.confidence[kRElbow], 1);
}

TEST(MapHumanoidJoints, AUserOverrideWinsAndAnUnknownLabelIsWarnedAbout) {
  const Names names = sided(kCentral,
                            {{"clav", "{s}Shoulder"},
                             {"upperarm", "{s}Arm"},
                             {"forearm", "{s}ForeArm"},
                             {"hand", "{s}Hand"},
                             {"thigh", "{s}UpLeg"},
                             {"shin", "{s}Leg"},
                             {"foot", "{s}Foot"}},
                            "Left", "Right");
  const Take take = read(names);
  std::vector<std::string> warnings;
  const JointMapping m =
      map_humanoid_joints(take.labels, take.parents, take.positions.topRows(1).cast<double>(),
                          {{"left wrist", "LeftForeArm"}, {"left knee", "NoSuchJoint"}}, &warnings);
  EXPECT_EQ(take.labels[m.column[kLWrist]], "LeftForeArm");
  EXPECT_EQ(take.labels[m.column[kLKnee]], "LeftLeg");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("NoSuchJoint"), std::string::npos);
}

TEST(MapHumanoidJoints, NamesWithoutAHierarchyStillMapByTheirWords) {
  const std::vector<std::string> labels = {"left_hip",   "right_hip",   "left_knee",     "right_knee",
                                           "left_ankle", "right_ankle", "left_shoulder", "right_shoulder",
                                           "left_elbow", "right_elbow", "left_wrist",    "right_wrist",
                                           "left_hand",  "right_hand"};
  const JointMapping m = map_humanoid_joints(labels, {}, MatrixRX());
  for (int k = 0; k < kEssentialCount; ++k) EXPECT_EQ(m.column[k], k) << keypoint_name(k);
  EXPECT_EQ(m.column[kLHand], 12);
}

TEST(PrepareBodyMotion, AZUpRigReadAsYUpIsTurnedUpright) {
  // The rig's Y-up offsets written as Z-up: swap so that the head lies along the file's Z.
  Names names = sided(kCentral,
                      {{"upperarm", "{s}Arm"},
                       {"forearm", "{s}ForeArm"},
                       {"hand", "{s}Hand"},
                       {"thigh", "{s}UpLeg"},
                       {"shin", "{s}Leg"},
                       {"foot", "{s}Foot"}},
                      "Left", "Right");
  Take take = read(names);
  // Lay the body down: the Z-up positions turned −90° about X (the head along −Y).
  for (Eigen::Index c = 0; c < take.positions.cols(); c += 3) {
    const Eigen::VectorXf y = take.positions.col(c + 1), z = take.positions.col(c + 2);
    take.positions.col(c + 1) = z, take.positions.col(c + 2) = -y;
  }
  auto body = prepare_body_motion(take);
  ASSERT_TRUE(body.ok()) << body.error().message;
  EXPECT_TRUE(body->mapping.turned_upright);
  const int head = body_model().index_of("LFHD"), ankle = body_model().index_of("LANK");
  EXPECT_GT(body->positions(0, 3 * head + 2), body->positions(0, 3 * ankle + 2) + 1.0)
      << "head above the feet";
  EXPECT_GT(body->mapping.height_m, 1.0);
  EXPECT_LT(body->mapping.height_m, 2.2);
}

TEST(PrepareBodyMotion, ARigWhoseUnitIsMisguessedIsScaledToHumanHeightByItsProportions) {
  Names names = sided(kCentral,
                      {{"upperarm", "{s}Arm"},
                       {"forearm", "{s}ForeArm"},
                       {"hand", "{s}Hand"},
                       {"thigh", "{s}UpLeg"},
                       {"shin", "{s}Leg"},
                       {"foot", "{s}Foot"}},
                      "Left", "Right");
  Take take = read(names);
  take.positions *= 2.6;  // a reader's wrong unit: a 4.5 m dancer
  auto body = prepare_body_motion(take);
  ASSERT_TRUE(body.ok()) << body.error().message;
  std::printf("height %.2f m, scale %.3f (%s)\n", body->mapping.height_m, body->mapping.scale,
              body->mapping.scale_basis.c_str());
  EXPECT_GT(body->mapping.height_m, 1.0);
  EXPECT_LT(body->mapping.height_m, 2.2);
  EXPECT_NE(body->mapping.scale, 1);
}

}  // namespace
}  // namespace keypose
