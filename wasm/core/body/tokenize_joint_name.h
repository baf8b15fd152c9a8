// A joint name as words: the first step of recognising a rig by its names rather than by a list of them.
//
// "mixamorig7:LeftUpLeg" → side L, word "upleg"; "CC_Base_L_Thigh" → L, "thigh"; "UpLeg_L" → L, "upleg";
// "l_upleg_JNT" → L, "upleg"; "DEF-thigh.L" → L, "thigh"; "Bip01 R Calf" → R, "calf"; "LEFTHIP" → L, "hip";
// "HeadTop_End" → no side, "headtop", end site; "__UpLeg_L" → a helper.
// Steps: the part after the last ':' or '|' (namespaces, Maya paths); words split at separators (_ . -
// space), lower→upper case changes and letter/digit changes; known rig prefixes (mixamorig, cc base, bip01,
// def, ...) and suffixes (jnt, joint, bone, bn) dropped; the first side word (left/right/l/r/lf/rt) in any
// position taken as the side, else "left"/"right" glued to the start or end of the name ("LEFTHIP",
// "hipleft"); a last word end/nub/tip marks an end site. Digits stay in the word ("spine2", "handindex1"). A
// single side letter glued to the word ("lThigh" splits, "lfemur" does not) is left to match_body_part, which
// knows the words.
#pragma once

#include <string>
#include <vector>

namespace keypose {

struct JointNameTokens {
  char side = 0;                   // 'L', 'R', or 0 when the name says no side
  std::string word;                // the remaining words joined, lower case ("upleg", "forearm", "spine2")
  std::vector<std::string> words;  // the same, one entry per word
  bool end_site = false;           // the name ends in end/nub/tip (a BVH End Site is "<parent>_end")
  bool helper = false;             // the name starts with '_' (MakeHuman's "__UpLeg_L" helpers)
};

JointNameTokens tokenize_joint_name(const std::string& name);

}  // namespace keypose
