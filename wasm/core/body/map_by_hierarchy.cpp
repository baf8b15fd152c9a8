#include "core/body/map_by_hierarchy.h"

#include <algorithm>
#include <functional>

#include <Eigen/Geometry>

namespace keypose {

namespace {

using Vec = Eigen::Vector3d;

struct Tree {
  const std::vector<int>& parents;
  const MatrixRX& rest;
  std::vector<std::vector<int>> children;
  Vec at(int j) const { return rest.block<1, 3>(0, 3 * j).transpose(); }
  std::vector<int> path_to_root(int j) const {
    std::vector<int> path;
    for (int k = j; k >= 0 && path.size() <= parents.size(); k = parents[k]) path.push_back(k);
    return path;
  }
  // The joints from `from` (excluded) down to `to` (included), or empty when `to` is not below `from`.
  std::vector<int> path_down(int from, int to) const {
    std::vector<int> up = path_to_root(to);
    const auto it = std::find(up.begin(), up.end(), from);
    if (it == up.end()) return {};
    std::vector<int> down(up.begin(), it);
    std::reverse(down.begin(), down.end());
    return down;
  }
  int common_ancestor(int a, int b) const {
    const std::vector<int> pa = path_to_root(a);
    for (int k : path_to_root(b))
      if (std::find(pa.begin(), pa.end(), k) != pa.end()) return k;
    return -1;
  }
  void leaves_below(int j, std::vector<int>& out) const {
    if (children[j].empty()) out.push_back(j);
    for (int c : children[j]) leaves_below(c, out);
  }
};

// Joints of a chain with near-duplicates (closer than 1 % of the chain's length to the kept one) merged.
std::vector<int> distinct_joints(const Tree& tree, const std::vector<int>& chain) {
  double length = 0;
  for (std::size_t i = 1; i < chain.size(); ++i) length += (tree.at(chain[i]) - tree.at(chain[i - 1])).norm();
  std::vector<int> kept;
  for (int j : chain)
    if (kept.empty() || (tree.at(j) - tree.at(kept.back())).norm() > 0.01 * length) kept.push_back(j);
  return kept;
}

// The index i in chain of the start of the two longest consecutive links (i, i+1, i+2), or -1.
int longest_two_links(const Tree& tree, const std::vector<int>& chain) {
  int best = -1;
  double best_length = 0;
  for (std::size_t i = 0; i + 2 < chain.size(); ++i) {
    const double l = (tree.at(chain[i + 1]) - tree.at(chain[i])).norm() +
                     (tree.at(chain[i + 2]) - tree.at(chain[i + 1])).norm();
    if (l > best_length) best_length = l, best = static_cast<int>(i);
  }
  return best;
}

struct Limb {
  int top = -1, middle = -1, end = -1, next = -1;
};

Limb limb_of(const Tree& tree, const std::vector<int>& chain) {
  const std::vector<int> joints = distinct_joints(tree, chain);
  const int i = longest_two_links(tree, joints);
  Limb limb;
  if (i < 0) return limb;
  limb.top = joints[i], limb.middle = joints[i + 1], limb.end = joints[i + 2];
  if (static_cast<std::size_t>(i) + 3 < joints.size()) limb.next = joints[i + 3];
  return limb;
}

}  // namespace

JointMapping map_by_hierarchy(const std::vector<int>& parents, const MatrixRX& rest,
                              const std::vector<bool>& skip) {
  JointMapping m;
  const int n = static_cast<int>(parents.size());
  if (n < 8 || rest.rows() < 1 || rest.cols() != 3 * n) return m;
  Tree tree{parents, rest, std::vector<std::vector<int>>(static_cast<std::size_t>(n))};
  auto skipped = [&](int j) { return !skip.empty() && skip[j]; };
  for (int j = 0; j < n; ++j)
    if (parents[j] >= 0 && parents[j] < n && !skipped(j)) tree.children[parents[j]].push_back(j);
  std::vector<int> leaves;
  for (int j = 0; j < n; ++j)
    if (!skipped(j) && (parents[j] >= 0 || !tree.children[j].empty()) && tree.children[j].empty())
      leaves.push_back(j);
  std::sort(leaves.begin(), leaves.end(), [&](int a, int b) { return tree.at(a).z() < tree.at(b).z(); });

  // Legs: the lowest pair of leaves that part at one joint with at least three distinct joints each.
  int pelvis = -1, leg_a = -1, leg_b = -1;
  for (std::size_t a = 0; a < leaves.size() && pelvis < 0; ++a)
    for (std::size_t b = a + 1; b < leaves.size() && pelvis < 0; ++b) {
      const int p = tree.common_ancestor(leaves[a], leaves[b]);
      if (p < 0) continue;
      const auto ca = tree.path_down(p, leaves[a]), cb = tree.path_down(p, leaves[b]);
      if (ca.empty() || cb.empty() || ca.front() == cb.front()) continue;
      std::vector<int> da = ca, db = cb;
      da.insert(da.begin(), p), db.insert(db.begin(), p);
      if (distinct_joints(tree, da).size() < 4 || distinct_joints(tree, db).size() < 4) continue;
      if (tree.at(p).z() < tree.at(leaves[a]).z()) continue;  // legs go down from the pelvis
      pelvis = p, leg_a = leaves[a], leg_b = leaves[b];
    }
  if (pelvis < 0) return m;
  auto chain_from = [&](int top, int leaf) {
    std::vector<int> c = tree.path_down(top, leaf);
    c.insert(c.begin(), top);
    return c;
  };
  const Limb leg1 = limb_of(tree, chain_from(pelvis, leg_a)), leg2 = limb_of(tree, chain_from(pelvis, leg_b));

  // Spine: pelvis to the highest leaf outside the two legs.
  const int leg1_branch = tree.path_down(pelvis, leg_a).front();
  const int leg2_branch = tree.path_down(pelvis, leg_b).front();
  int top_leaf = -1;
  for (auto it = leaves.rbegin(); it != leaves.rend() && top_leaf < 0; ++it) {
    const auto path = tree.path_down(pelvis, *it);
    if (!path.empty() && path.front() != leg1_branch && path.front() != leg2_branch) top_leaf = *it;
  }
  Limb arm1, arm2;
  if (top_leaf >= 0) {
    std::vector<int> spine = chain_from(pelvis, top_leaf);
    // Side branches off the spine, by how far their leaves reach from where they leave it.
    struct Branch {
      int from_index, root;
      int leaf;
      double reach;
    };
    std::vector<Branch> branches;
    for (std::size_t i = 0; i < spine.size(); ++i)
      for (int c : tree.children[spine[i]]) {
        if ((i + 1 < spine.size() && c == spine[i + 1]) || c == leg1_branch || c == leg2_branch) continue;
        std::vector<int> below;
        tree.leaves_below(c, below);
        Branch b{static_cast<int>(i), c, -1, 0};
        for (int l : below)
          if (const double r = (tree.at(l) - tree.at(spine[i])).norm(); r > b.reach) b.reach = r, b.leaf = l;
        if (b.leaf >= 0) branches.push_back(b);
      }
    std::sort(branches.begin(), branches.end(),
              [](const Branch& a, const Branch& b) { return a.reach > b.reach; });
    if (branches.size() >= 2) {
      arm1 = limb_of(tree, chain_from(spine[branches[0].from_index], branches[0].leaf));
      arm2 = limb_of(tree, chain_from(spine[branches[1].from_index], branches[1].leaf));
      const int arms_from = std::max(branches[0].from_index, branches[1].from_index);
      const int neck_index = arms_from + 1;
      if (static_cast<std::size_t>(neck_index) < spine.size() && spine[neck_index] != top_leaf) {
        m.column[kNeck] = spine[neck_index];
        if (static_cast<std::size_t>(neck_index + 1) < spine.size()) m.column[kHead] = spine[neck_index + 1];
        if (m.column[kHead] != top_leaf && m.column[kHead] >= 0) m.column[kHeadTop] = top_leaf;
      }
    }
  }

  // Sides: right = forwards × up, forwards from heel to toe.
  Vec forward = Vec::Zero();
  for (const Limb& leg : {leg1, leg2})
    if (leg.next >= 0) forward += tree.at(leg.next) - tree.at(leg.end);
  forward.z() = 0;
  const bool toes = forward.norm() > 1e-6;
  const Vec right = toes ? Vec(forward.normalized().cross(Vec::UnitZ())) : Vec(-Vec::UnitX());
  const double confidence = toes ? 0.5 : 0.3;
  auto assign = [&](const Limb& a, const Limb& b, int top_k, int middle_k, int end_k, int next_k,
                    int origin) {
    if (a.top < 0 || b.top < 0) return;
    const bool a_right =
        (tree.at(a.top) - tree.at(origin)).dot(right) > (tree.at(b.top) - tree.at(origin)).dot(right);
    const Limb& left = a_right ? b : a;
    const Limb& rightl = a_right ? a : b;
    for (const auto& [limb, side] : {std::pair<const Limb*, int>{&left, 0}, {&rightl, 1}}) {
      m.column[top_k + side] = limb->top, m.column[middle_k + side] = limb->middle;
      m.column[end_k + side] = limb->end, m.column[next_k + side] = limb->next;
    }
  };
  assign(leg1, leg2, kLHip, kLKnee, kLAnkle, kLToe, pelvis);
  assign(arm1, arm2, kLShoulder, kLElbow, kLWrist, kLHand, pelvis);
  for (int k = 0; k < kKeypointCount; ++k)
    if (m.column[k] >= 0) m.confidence[k] = confidence, ++m.from_hierarchy;
  return m;
}

}  // namespace keypose
