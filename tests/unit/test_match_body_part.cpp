// Body-part synonyms across rigs, the sided/unsided readings of hip and head, and the joints to skip.
#include "core/body/match_body_part.h"

#include <gtest/gtest.h>

namespace keypose {
namespace {

BodyPartMatch match(const char* name) {
  return match_body_part(tokenize_joint_name(name));
}

TEST(MatchBodyPart, SynonymsOfEachPartAreRecognised) {
  const std::pair<const char*, BodyPart> cases[] = {
      {"LeftUpLeg", BodyPart::kThigh},
      {"thigh_l", BodyPart::kThigh},
      {"lfemur", BodyPart::kThigh},
      {"RightHip", BodyPart::kThigh},
      {"LeftLeg", BodyPart::kShin},
      {"calf_r", BodyPart::kShin},
      {"LoLeg_L", BodyPart::kShin},
      {"LEFTKNEE", BodyPart::kShin},
      {"ltibia", BodyPart::kShin},
      {"LeftFoot", BodyPart::kFoot},
      {"RightAnkle", BodyPart::kAnkle},
      {"LeftToeBase", BodyPart::kToe},
      {"ball_l", BodyPart::kToe},
      {"LEFTBIGTOE", BodyPart::kToe},
      {"lCollar", BodyPart::kClavicle},
      {"clavicle_l", BodyPart::kClavicle},
      {"LeftShoulder", BodyPart::kShoulder},
      {"lShldr", BodyPart::kUpperArm},
      {"LeftArm", BodyPart::kUpperArm},
      {"lhumerus", BodyPart::kUpperArm},
      {"UpArm_L", BodyPart::kUpperArm},
      {"LeftForeArm", BodyPart::kForearm},
      {"lowerarm_r", BodyPart::kForearm},
      {"RightElbow", BodyPart::kForearm},
      {"lradius", BodyPart::kForearm},
      {"LeftHand", BodyPart::kHand},
      {"LeftWrist", BodyPart::kWrist},
      {"abdomen", BodyPart::kSpine},
      {"Chest4", BodyPart::kSpine},
      {"UpperChest", BodyPart::kSpine},
      {"Neck1", BodyPart::kNeck},
      {"lowerneck", BodyPart::kNeck},
      {"Head", BodyPart::kHead},
      {"HeadTop_End", BodyPart::kHeadTop},
      {"hip", BodyPart::kPelvis},
      {"Hips", BodyPart::kPelvis},
      {"LEFTEAR", BodyPart::kHeadSide},
      {"head_left", BodyPart::kHeadSide},
      {"LeftHandThumb1", BodyPart::kThumb},
      {"LeftHandIndex1", BodyPart::kFinger},
      {"lMid1", BodyPart::kFinger},
      {"LeftHeel", BodyPart::kHeel},
  };
  for (const auto& [name, part] : cases)
    EXPECT_EQ(static_cast<int>(match(name).part), static_cast<int>(part)) << name;
}

TEST(MatchBodyPart, AGluedSideLetterGivesTheSideWithLessConfidence) {
  const BodyPartMatch m = match("rfemur");
  EXPECT_EQ(m.side, 'R');
  EXPECT_LT(m.confidence, 1);
  EXPECT_EQ(match("LeftUpLeg").confidence, 1);
}

TEST(MatchBodyPart, HelperTwistIkControlAndFaceJointsAreSkipped) {
  for (const char* name : {"__UpLeg_L", "LeftUpLegRoll", "upperarm_twist_01_l", "ik_foot_l", "LeftFootCtrl",
                           "LeftEye", "Jaw", "Tongue1", "LEFTSMALLTOE", "lhipjoint", "NOSE"})
    EXPECT_EQ(static_cast<int>(match(name).part), static_cast<int>(BodyPart::kSkip)) << name;
}

}  // namespace
}  // namespace keypose
