// Joint names of many rigs as side + body word.
#include "core/body/tokenize_joint_name.h"

#include <gtest/gtest.h>

namespace keypose {
namespace {

struct Case {
  const char* name;
  char side;
  const char* word;
  bool end_site;
};

TEST(TokenizeJointName, PrefixesSuffixesAndSideWordsInAnyPositionAreTakenOff) {
  const Case cases[] = {
      {"mixamorig7:LeftUpLeg", 'L', "upleg", false},
      {"mixamorig:RightForeArm", 'R', "forearm", false},
      {"CC_Base_L_Thigh", 'L', "thigh", false},
      {"UpLeg_L", 'L', "upleg", false},
      {"l_upleg_JNT", 'L', "upleg", false},
      {"DEF-thigh.L", 'L', "thigh", false},
      {"Bip01 R Calf", 'R', "calf", false},
      {"LEFTHIP", 'L', "hip", false},
      {"RIGHTHANDINDEX1", 'R', "handindex1", false},
      {"lThigh", 'L', "thigh", false},
      {"thigh_l", 'L', "thigh", false},
      {"HipLeft", 'L', "hip", false},
      {"HeadTop_End", 0, "headtop", true},
      {"LeftToe_End", 'L', "toe", true},
      {"Spine2", 0, "spine2", false},
      {"LeftUpperLeg", 'L', "upperleg", false},
      {"Matt:Hips", 0, "hips", false},
      {"lfemur", 0, "lfemur", false},
  };
  for (const Case& c : cases) {
    const JointNameTokens t = tokenize_joint_name(c.name);
    EXPECT_EQ(t.side, c.side) << c.name;
    EXPECT_EQ(t.word, c.word) << c.name;
    EXPECT_EQ(t.end_site, c.end_site) << c.name;
  }
}

TEST(TokenizeJointName, ALeadingUnderscoreMarksAHelper) {
  EXPECT_TRUE(tokenize_joint_name("__UpLeg_L").helper);
  EXPECT_FALSE(tokenize_joint_name("UpLeg_L").helper);
}

}  // namespace
}  // namespace keypose
