#include "core/body/match_body_part.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace keypose {

namespace {

const std::map<std::string, BodyPart>& synonyms() {
  static const std::map<std::string, BodyPart> kSynonyms = {
      {"hips", BodyPart::kPelvis},      {"pelvis", BodyPart::kPelvis},     {"root", BodyPart::kPelvis},
      {"spine", BodyPart::kSpine},      {"abdomen", BodyPart::kSpine},     {"chest", BodyPart::kSpine},
      {"upperchest", BodyPart::kSpine}, {"torso", BodyPart::kSpine},       {"thorax", BodyPart::kSpine},
      {"back", BodyPart::kSpine},       {"lowerback", BodyPart::kSpine},   {"upperback", BodyPart::kSpine},
      {"waist", BodyPart::kSpine},      {"neck", BodyPart::kNeck},         {"lowerneck", BodyPart::kNeck},
      {"upperneck", BodyPart::kNeck},   {"head", BodyPart::kHead},         {"headtop", BodyPart::kHeadTop},
      {"ear", BodyPart::kHeadSide},     {"collar", BodyPart::kClavicle},   {"clavicle", BodyPart::kClavicle},
      {"clav", BodyPart::kClavicle},    {"shoulder", BodyPart::kShoulder}, {"arm", BodyPart::kUpperArm},
      {"uparm", BodyPart::kUpperArm},   {"upperarm", BodyPart::kUpperArm}, {"humerus", BodyPart::kUpperArm},
      {"shldr", BodyPart::kUpperArm},   {"forearm", BodyPart::kForearm},   {"loarm", BodyPart::kForearm},
      {"lowerarm", BodyPart::kForearm}, {"radius", BodyPart::kForearm},    {"ulna", BodyPart::kForearm},
      {"elbow", BodyPart::kForearm},    {"wrist", BodyPart::kWrist},       {"hand", BodyPart::kHand},
      {"palm", BodyPart::kHand},        {"thigh", BodyPart::kThigh},       {"upleg", BodyPart::kThigh},
      {"upperleg", BodyPart::kThigh},   {"femur", BodyPart::kThigh},       {"shin", BodyPart::kShin},
      {"calf", BodyPart::kShin},        {"leg", BodyPart::kShin},          {"lowerleg", BodyPart::kShin},
      {"loleg", BodyPart::kShin},       {"tibia", BodyPart::kShin},        {"knee", BodyPart::kShin},
      {"shank", BodyPart::kShin},       {"ankle", BodyPart::kAnkle},       {"foot", BodyPart::kFoot},
      {"toe", BodyPart::kToe},          {"toes", BodyPart::kToe},          {"toebase", BodyPart::kToe},
      {"ball", BodyPart::kToe},         {"bigtoe", BodyPart::kToe},        {"heel", BodyPart::kHeel},
  };
  return kSynonyms;
}

bool contains(const std::string& word, const char* part) {
  return word.find(part) != std::string::npos;
}

bool is_skipped(const JointNameTokens& t) {
  if (t.helper) return true;
  static const char* const kWholeWords[] = {"ik",  "fk",  "ctrl", "ctl", "pole", "null", "dummy", "target",
                                            "aux", "mch", "lid",  "lip", "eye",  "jaw",  "nose",  "mouth"};
  for (const auto& w : t.words)
    for (const char* s : kWholeWords)
      if (w == s) return true;
  static const char* const kParts[] = {
      "twist", "roll", "control", "helper", "socket", "prop", "weapon", "corrective", "jiggle",   "tongue",
      "teeth", "brow", "cheek",   "eyelid", "breast", "hair", "skirt",  "tail",       "smalltoe", "hipjoint"};
  for (const char* s : kParts)
    if (contains(t.word, s)) return true;
  return t.word.rfind("eye", 0) == 0;
}

BodyPart finger_of(const std::string& word) {
  if (contains(word, "thumb")) return BodyPart::kThumb;
  for (const char* f : {"index", "middle", "mid", "ring", "pinky", "pinkie", "little", "finger", "carpal"})
    if (contains(word, f)) return BodyPart::kFinger;
  return BodyPart::kUnknown;
}

// A word's trailing number: "spine2" → ("spine", 2).
std::pair<std::string, int> split_number(const std::string& word) {
  std::size_t end = word.size();
  while (end > 0 && std::isdigit(static_cast<unsigned char>(word[end - 1]))) --end;
  if (end == 0 || end == word.size()) return {word, 0};
  return {word.substr(0, end), std::stoi(word.substr(end, 6))};
}

// The part of an unsided word, with the hip/head/foot words read by what the name says besides.
BodyPart part_of(const std::string& stem, const JointNameTokens& t, char side) {
  if (stem == "hip") return side ? BodyPart::kThigh : BodyPart::kPelvis;
  if (stem == "head" && side) return BodyPart::kHeadSide;
  if (stem == "head" && t.end_site) return BodyPart::kHeadTop;
  if ((stem == "foot" || stem == "ankle") && t.end_site) return BodyPart::kToe;
  if ((stem == "hand" || stem == "wrist") && t.end_site) return BodyPart::kFinger;
  const auto it = synonyms().find(stem);
  return it == synonyms().end() ? BodyPart::kUnknown : it->second;
}

}  // namespace

BodyPartMatch match_body_part(const JointNameTokens& t) {
  BodyPartMatch m;
  m.side = t.side;
  if (t.word.empty()) return m;
  if (is_skipped(t)) {
    m.part = BodyPart::kSkip;
    return m;
  }
  const auto [stem, order] = split_number(t.word);
  m.order = order;
  if (const BodyPart finger = finger_of(t.word); finger != BodyPart::kUnknown) {
    m.part = finger;
    m.confidence = t.side ? 1.0 : 0.5;
    if (!t.side && (t.word[0] == 'l' || t.word[0] == 'r'))  // "lthumb", "rindex1"
      m.side = t.word[0] == 'l' ? 'L' : 'R', m.confidence = 0.9;
    return m;
  }
  m.part = part_of(stem, t, t.side);
  m.confidence = 1.0;
  if (m.part == BodyPart::kUnknown && !t.side && stem.size() > 2 && (stem[0] == 'l' || stem[0] == 'r')) {
    const char side = stem[0] == 'l' ? 'L' : 'R';
    const BodyPart glued = part_of(stem.substr(1), t, side);
    if (glued != BodyPart::kUnknown && glued != BodyPart::kPelvis) {
      m.part = glued, m.side = side, m.confidence = 0.9;
    }
  }
  if (m.part == BodyPart::kUnknown) m.confidence = 0;
  return m;
}

}  // namespace keypose
