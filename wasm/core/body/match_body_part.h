// The body part a joint's name says, from its words (tokenize_joint_name): synonyms across rigs.
//
//   pelvis     hips, hip (without a side), pelvis, root
//   spine      spine, abdomen, chest, upperchest, torso, thorax, back, lowerback, upperback, waist
//   neck       neck, lowerneck, upperneck           head      head         head top   headtop, head end site
//   head side  ear, head with a side (head_left)
//   clavicle   collar, clavicle, clav               shoulder  shoulder (the clavicle or the upper arm: the
//                                                             rig's other names and hierarchy decide)
//   upper arm  arm, uparm, upperarm, humerus, shldr forearm   forearm, loarm, lowerarm, radius, ulna, elbow
//   wrist      wrist                                hand      hand, palm
//   thumb      thumb…                               finger    index, middle, mid, ring, pinky, little, finger
//   thigh      thigh, upleg, upperleg, femur, hip (with a side)
//   shin       shin, calf, leg, lowerleg, loleg, tibia, knee, shank
//   ankle      ankle                                foot      foot (a foot/ankle end site is a toe)
//   toe        toe, toes, toebase, ball, bigtoe     heel      heel
// Trailing digits are ignored ("spine2", "chest4", "neck1"; a finger's digits are kept in `order`).
// Skipped (part kSkip): helpers (names starting with '_'), twist/roll/IK/control/pole/target joints, face
// (eye, jaw, tongue, lip, brow, cheek, teeth, nose, mouth) and props.
// A single side letter glued to a known word ("lfemur", "rshldr") gives the side (confidence 0.9).
#pragma once

#include "core/body/tokenize_joint_name.h"

namespace keypose {

enum class BodyPart {
  kUnknown,
  kSkip,
  kPelvis,
  kSpine,
  kNeck,
  kHead,
  kHeadTop,
  kHeadSide,
  kClavicle,
  kShoulder,
  kUpperArm,
  kForearm,
  kWrist,
  kHand,
  kThumb,
  kFinger,
  kThigh,
  kShin,
  kAnkle,
  kFoot,
  kToe,
  kHeel,
};

struct BodyPartMatch {
  BodyPart part = BodyPart::kUnknown;
  char side = 0;          // 'L', 'R', 0
  double confidence = 0;  // 1 for an exact synonym with its side, 0.9 for a glued side letter
  int order = 0;          // the word's trailing number (spine2 → 2, index1 → 1), 0 when none
};

BodyPartMatch match_body_part(const JointNameTokens& tokens);

}  // namespace keypose
