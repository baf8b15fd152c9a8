#include "core/archive/search_vector.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/body/body_model.h"

namespace keypose {
namespace {

using Vec = std::array<double, 3>;

Vec sub(const Vec& a, const Vec& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec mid(const Vec& a, const Vec& b) {
  return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
}
double norm(const Vec& a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}
double distance(const Vec& a, const Vec& b) {
  return norm(sub(a, b));
}
// The angle at b between b→a and b→c, in half turns (0 folded, 1 straight).
double bend(const Vec& a, const Vec& b, const Vec& c) {
  const Vec u = sub(a, b), v = sub(c, b);
  const double nu = norm(u), nv = norm(v);
  if (!(nu > 1e-9 && nv > 1e-9)) return 1;
  const double cosine = std::clamp((u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (nu * nv), -1.0, 1.0);
  return std::acos(cosine) / M_PI;
}

// The descriptor slot of each body-model marker (−1 for LTHI).
const std::array<int, kBodyMarkerCount>& slot_of_marker() {
  static const auto slots = [] {
    std::array<int, kBodyMarkerCount> out{};
    out.fill(-1);
    const auto& markers = pose_descriptor_markers();
    for (int s = 0; s < kPoseDescriptorMarkers; ++s) out[markers[s]] = s;
    return out;
  }();
  return slots;
}

// A named joint of the descriptor (the mean of its markers), body heights, axes x right, y front, z up.
class Pose {
 public:
  explicit Pose(const PoseDescriptor& d) : d_(d) {}
  Vec at(const char* name) const {
    const int s = slot_of_marker()[body_model().index_of(name)];
    return {d_[3 * s], d_[3 * s + 1], d_[3 * s + 2]};
  }
  Vec mean(const char* a, const char* b) const { return mid(at(a), at(b)); }

 private:
  const PoseDescriptor& d_;
};

constexpr int kRelations = 45;  // the relations below; the vector is padded to a multiple of 4
constexpr int kRelationalSize = (kRelations + 3) / 4 * 4;

// The relations and, in the same order, whether each is of the lower body. One side's relations are
// followed by the other's, so the mirror image swaps them.
void relations(const PoseDescriptor& descriptor, float* out, bool* lower) {
  const Pose p(descriptor);
  const Vec head = mid(p.mean("LFHD", "RFHD"), p.mean("LBHD", "RBHD"));
  const Vec chest = p.mean("CLAV", "STRN");
  const Vec neck = p.at("C7");
  const Vec waist = mid(p.mean("LFWT", "RFWT"), p.mean("LBWT", "RBWT"));
  int n = 0;
  auto put = [&](double value, bool is_lower) {
    out[n] = std::isfinite(value) ? static_cast<float>(value) : 0.f;
    lower[n] = is_lower;
    ++n;
  };
  // The trunk: lean forward and sideways (neck over waist), the head's bow, the shoulders' twist against
  // the pelvis (which faces +y) as the shoulder axis's forward component.
  put(neck[1] - waist[1], false);
  put(neck[0] - waist[0], false);
  put(head[1] - neck[1], false);
  put(p.at("RSHO")[1] - p.at("LSHO")[1], false);
  put(neck[2] - waist[2], false);  // a bow shortens it
  const Vec lhand = p.mean("LWRA", "LWRB"), rhand = p.mean("RWRA", "RWRB");
  const Vec lfoot = p.mean("LANK", "LTOE"), rfoot = p.mean("RANK", "RTOE");
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const Vec hand = left ? lhand : rhand;
    const Vec shoulder = p.at(left ? "LSHO" : "RSHO");
    const Vec elbow = p.at(left ? "LELB" : "RELB");
    const double outward = left ? -1 : 1;                         // x towards this side
    put(hand[2] - head[2], false);                                // hand above the head
    put(hand[2] - shoulder[2], false);                            // hand above the shoulder
    put(hand[1] - chest[1], false);                               // hand in front of the chest
    put(outward * (hand[0] - shoulder[0]), false);                // hand out to the side
    put(bend(shoulder, elbow, hand), false);                      // elbow bent
    put(distance(hand, head), false);                             // hand near the head
    put(distance(hand, waist), false);                            // hand near the hip
    put(elbow[2] - shoulder[2], false);                           // elbow raised
    put(outward * (hand[0] - (left ? rhand : lhand)[0]), false);  // hands crossed
  }
  put(distance(lhand, rhand), false);
  put(lhand[2] - rhand[2], false);
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const Vec hip = p.mean(left ? "LFWT" : "RFWT", left ? "LBWT" : "RBWT");
    const Vec knee = p.at(left ? "LKNE" : "RKNE");
    const Vec ankle = p.at(left ? "LANK" : "RANK");
    const Vec foot = left ? lfoot : rfoot;
    const Vec other = left ? rfoot : lfoot;
    const double outward = left ? -1 : 1;
    put(bend(hip, knee, ankle), true);        // knee bent
    put(knee[2] - hip[2], true);              // thigh raised
    put(foot[1] - other[1], true);            // foot in front of the other
    put(foot[2] - other[2], true);            // foot raised above the other
    put(outward * (foot[0] - hip[0]), true);  // foot out to the side
    put(foot[1] - waist[1], true);            // foot in front of the body
    put(p.at(left ? "LTOE" : "RTOE")[2] - p.at(left ? "LHEE" : "RHEE")[2], true);  // on the toes / heel
    put(outward * (p.at(left ? "LTOE" : "RTOE")[0] - p.at(left ? "LHEE" : "RHEE")[0]), true);  // turnout
  }
  put(distance(lfoot, rfoot), true);
  put(distance(p.at("LKNE"), p.at("RKNE")), true);
  put(waist[2] - (lfoot[2] + rfoot[2]) / 2, true);  // crouch: the waist's height over the feet
  put(head[2] - (lfoot[2] + rfoot[2]) / 2, true);   // the whole body's height over the feet
  static_cast<void>(kRelations);
  // n == kRelations (asserted by the unit test through search_vector_size).
  for (; n < kRelationalSize; ++n) {
    out[n] = 0;
    lower[n] = false;
  }
}

}  // namespace

const char* search_vector_kind_name(SearchVectorKind kind) {
  return kind == SearchVectorKind::kRelational ? "relational" : "positions";
}

Result<SearchVectorKind> parse_search_vector_kind(const std::string& name) {
  if (name == "positions") return SearchVectorKind::kPositions;
  if (name == "relational") return SearchVectorKind::kRelational;
  return make_error(ErrorCode::kInvalidArgument,
                    "descriptor kind '" + name + "' is not one of positions, relational");
}

int search_vector_size(SearchVectorKind kind) {
  return kind == SearchVectorKind::kRelational ? kRelationalSize : kPoseDescriptorSize;
}

void append_search_vector(SearchVectorKind kind, const PoseDescriptor& descriptor,
                          std::vector<float>& block) {
  if (kind == SearchVectorKind::kPositions) {
    block.insert(block.end(), descriptor.begin(), descriptor.end());
    return;
  }
  float values[kRelationalSize];
  bool lower[kRelationalSize];
  relations(descriptor, values, lower);
  block.insert(block.end(), values, values + kRelationalSize);
}

std::vector<float> search_vector(SearchVectorKind kind, const PoseDescriptor& descriptor) {
  std::vector<float> out;
  out.reserve(static_cast<std::size_t>(search_vector_size(kind)));
  append_search_vector(kind, descriptor, out);
  return out;
}

std::vector<float> search_vector_weights(SearchVectorKind kind, PoseRegion region) {
  std::vector<float> weights;
  if (kind == SearchVectorKind::kPositions) {
    const std::vector<bool> slots = pose_region_slots(region);
    for (int i = 0; i < kPoseDescriptorSize; ++i) weights.push_back(slots[i / 3] ? 1.f : 0.f);
    return weights;
  }
  float values[kRelationalSize];
  bool lower[kRelationalSize];
  relations(PoseDescriptor{}, values, lower);
  // Padding is marked upper body by relations(); it is zero in every vector, so its weight does not matter
  // for the distance, but it is 0 to say so.
  for (int i = 0; i < kRelationalSize; ++i) {
    const bool padding = i >= kRelations;
    const bool inside = region == PoseRegion::kWholeBody || (region == PoseRegion::kLowerBody) == lower[i];
    weights.push_back(!padding && inside ? 1.f : 0.f);
  }
  return weights;
}

}  // namespace keypose
