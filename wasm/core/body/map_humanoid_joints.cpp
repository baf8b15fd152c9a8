#include "core/body/map_humanoid_joints.h"

#include <algorithm>
#include <functional>

#include "core/body/map_by_hierarchy.h"
#include "core/body/match_body_part.h"
#include "core/body/name_rig_convention.h"

namespace keypose {

namespace {

struct Joint {
  BodyPartMatch match;
  bool end_site = false;
  int depth = 0;
};

class Recogniser {
 public:
  Recogniser(const std::vector<std::string>& labels, const std::vector<int>& parents, const MatrixRX& rest)
      : parents_(parents), rest_(rest), n_(static_cast<int>(labels.size())) {
    tree_ = static_cast<int>(parents.size()) == n_;
    for (int j = 0; j < n_; ++j) {
      const JointNameTokens t = tokenize_joint_name(labels[j]);
      Joint joint{match_body_part(t), t.end_site, 0};
      if (tree_)
        for (int k = parents[j]; k >= 0 && joint.depth <= n_; k = parents[k]) ++joint.depth;
      joints_.push_back(joint);
    }
    if (tree_) {
      children_.resize(static_cast<std::size_t>(n_));
      for (int j = 0; j < n_; ++j)
        if (parents[j] >= 0 && parents[j] < n_) children_[parents[j]].push_back(j);
    }
  }

  bool tree() const { return tree_; }
  BodyPart part(int j) const { return joints_[j].match.part; }
  bool skipped(int j) const { return part(j) == BodyPart::kSkip; }
  std::vector<bool> skip_mask() const {
    std::vector<bool> mask(static_cast<std::size_t>(n_));
    for (int j = 0; j < n_; ++j) mask[j] = skipped(j);
    return mask;
  }

  // The joints named `part` on `side` (0: unsided), best first; `within` limits them to below a joint.
  std::vector<int> named(BodyPart p, char side, int within = -1) const {
    std::vector<int> out;
    for (int j = 0; j < n_; ++j)
      if (part(j) == p && joints_[j].match.side == side && (within < 0 || is_below(j, within)))
        out.push_back(j);
    std::stable_sort(out.begin(), out.end(), [&](int a, int b) {
      const Joint &x = joints_[a], &y = joints_[b];
      if (x.end_site != y.end_site) return !x.end_site;
      if (x.depth != y.depth) return x.depth < y.depth;
      return x.match.order < y.match.order;
    });
    return out;
  }
  int first_named(std::initializer_list<BodyPart> parts, char side, int within = -1) const {
    for (BodyPart p : parts)
      if (const auto c = named(p, side, within); !c.empty()) return c.front();
    return -1;
  }

  bool is_below(int j, int ancestor) const {
    if (!tree_) return true;
    for (int k = parents_[j]; k >= 0; k = parents_[k])
      if (k == ancestor) return true;
    return false;
  }

  // The nearest ancestor of j that is not skipped and not at j's place.
  int parent_joint(int j) const {
    for (int k = parents_[j]; k >= 0; k = parents_[k])
      if (!skipped(k) && !same_place(j, k)) return k;
    return -1;
  }
  // The child of j (not skipped, not a heel) with the most joints below it.
  int main_child(int j) const {
    int best = -1, best_size = -1;
    for (int c : children_[j]) {
      if (skipped(c) || part(c) == BodyPart::kHeel) continue;
      if (const int s = subtree_size(c); s > best_size) best = c, best_size = s;
    }
    return best;
  }

 private:
  bool same_place(int a, int b) const {
    if (rest_.rows() < 1 || rest_.cols() != 3 * n_) return false;
    return (rest_.block<1, 3>(0, 3 * a) - rest_.block<1, 3>(0, 3 * b)).norm() < 1e-6;
  }
  int subtree_size(int j) const {
    int s = 1;
    for (int c : children_[j]) s += subtree_size(c);
    return s;
  }

  const std::vector<int>& parents_;
  const MatrixRX& rest_;
  int n_;
  bool tree_ = false;
  std::vector<Joint> joints_;
  std::vector<std::vector<int>> children_;
};

void set(JointMapping& m, int k, int column, double confidence) {
  if (column < 0) return;
  m.column[k] = column;
  m.confidence[k] = confidence;
}

void map_leg(const Recogniser& r, char side, int o, JointMapping& m) {
  const int knee = r.first_named({BodyPart::kShin}, side);
  set(m, kLKnee + o, knee, 1);
  if (!r.tree()) {
    set(m, kLHip + o, r.first_named({BodyPart::kThigh}, side), 1);
    set(m, kLAnkle + o, r.first_named({BodyPart::kAnkle, BodyPart::kFoot}, side), 1);
    set(m, kLToe + o, r.first_named({BodyPart::kToe}, side), 1);
    set(m, kLHeel + o, r.first_named({BodyPart::kHeel}, side), 1);
    return;
  }
  if (knee < 0) return;
  const int hip = r.parent_joint(knee);
  set(m, kLHip + o, hip, hip >= 0 && r.part(hip) == BodyPart::kThigh ? 1 : 0.8);
  int ankle = r.first_named({BodyPart::kAnkle, BodyPart::kFoot}, side, knee);
  if (ankle < 0) ankle = r.main_child(knee);
  set(m, kLAnkle + o, ankle, ankle >= 0 && r.part(ankle) != BodyPart::kUnknown ? 1 : 0.8);
  if (ankle < 0) return;
  int toe = r.first_named({BodyPart::kToe}, side, ankle);
  if (toe < 0) toe = r.main_child(ankle);
  set(m, kLToe + o, toe, toe >= 0 && r.part(toe) == BodyPart::kToe ? 1 : 0.8);
  set(m, kLHeel + o, r.first_named({BodyPart::kHeel}, side), 1);
}

void map_arm(const Recogniser& r, char side, int o, JointMapping& m) {
  const int elbow = r.first_named({BodyPart::kForearm}, side);
  set(m, kLElbow + o, elbow, 1);
  if (!r.tree()) {
    set(m, kLShoulder + o, r.first_named({BodyPart::kUpperArm, BodyPart::kShoulder}, side), 1);
    const int wrist = r.first_named({BodyPart::kWrist, BodyPart::kHand}, side);
    set(m, kLWrist + o, wrist, 1);
    const int hand =
        wrist >= 0 && r.part(wrist) == BodyPart::kWrist ? r.first_named({BodyPart::kHand}, side) : -1;
    set(m, kLHand + o, hand >= 0 ? hand : r.first_named({BodyPart::kFinger}, side), 1);
    set(m, kLThumb + o, r.first_named({BodyPart::kThumb}, side), 1);
    return;
  }
  if (elbow < 0) return;
  const int shoulder = r.parent_joint(elbow);
  const bool named_arm =
      shoulder >= 0 && (r.part(shoulder) == BodyPart::kUpperArm || r.part(shoulder) == BodyPart::kShoulder);
  set(m, kLShoulder + o, shoulder, named_arm ? 1 : 0.8);
  int wrist = r.first_named({BodyPart::kWrist, BodyPart::kHand}, side, elbow);
  if (wrist < 0) wrist = r.main_child(elbow);
  set(m, kLWrist + o, wrist, wrist >= 0 && r.part(wrist) != BodyPart::kUnknown ? 1 : 0.8);
  if (wrist < 0) return;
  int hand = r.part(wrist) == BodyPart::kWrist ? r.first_named({BodyPart::kHand}, side, wrist) : -1;
  if (hand < 0) hand = r.first_named({BodyPart::kFinger}, side, wrist);
  if (hand < 0) hand = r.main_child(wrist);
  set(m, kLHand + o, hand, 1);
  set(m, kLThumb + o, r.first_named({BodyPart::kThumb}, side, wrist), 1);
}

}  // namespace

JointMapping map_humanoid_joints(const std::vector<std::string>& labels, const std::vector<int>& parents,
                                 const MatrixRX& rest,
                                 const std::vector<std::pair<std::string, std::string>>& overrides,
                                 std::vector<std::string>* warnings) {
  const Recogniser r(labels, parents, rest);
  JointMapping m;
  for (const auto& [side, o] : {std::pair<char, int>{'L', 0}, {'R', 1}}) {
    map_leg(r, side, o, m);
    map_arm(r, side, o, m);
  }
  set(m, kNeck, r.first_named({BodyPart::kNeck}, 0), 1);
  const int head = r.first_named({BodyPart::kHead}, 0);
  set(m, kHead, head, 1);
  set(m, kHeadTop, r.first_named({BodyPart::kHeadTop}, 0, r.tree() ? head : -1), 1);
  if (m.column[kHeadTop] < 0 && head >= 0 && r.tree()) {
    const int top = r.main_child(head);
    if (top >= 0 && r.part(top) != BodyPart::kHeadSide) set(m, kHeadTop, top, 0.8);
  }
  set(m, kHeadLeft, r.first_named({BodyPart::kHeadSide}, 'L'), 1);
  set(m, kHeadRight, r.first_named({BodyPart::kHeadSide}, 'R'), 1);

  // What the names left out, from the hierarchy alone.
  bool complete = true;
  for (int k = 0; k < kEssentialCount; ++k) complete = complete && m.column[k] >= 0;
  if (!complete && r.tree()) {
    const JointMapping h = map_by_hierarchy(parents, rest, r.skip_mask());
    for (int k = 0; k < kKeypointCount; ++k) {
      if (m.column[k] >= 0 || h.column[k] < 0) continue;
      if (std::find(m.column.begin(), m.column.end(), h.column[k]) != m.column.end()) continue;
      set(m, k, h.column[k], h.confidence[k]);
      ++m.from_hierarchy;
    }
  }

  for (const auto& [part_name, label] : overrides) {
    const int k = keypoint_from_name(part_name);
    const auto it = std::find(labels.begin(), labels.end(), label);
    if (k < 0 || it == labels.end()) {
      if (warnings)
        warnings->push_back(
            "mapping: " +
            (k < 0 ? "no body part '" + part_name + "'" : "no joint '" + label + "' for the " + part_name) +
            " in this file; the automatic choice stays");
      continue;
    }
    set(m, k, static_cast<int>(it - labels.begin()), 1);
  }
  m.rig = name_rig_convention(labels);
  return m;
}

}  // namespace keypose
