#include "core/archive/nearest_poses.h"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

#include "core/body/body_model.h"

namespace keypose {
namespace {

static_assert(sizeof(PoseDescriptor) == sizeof(float) * kPoseDescriptorSize, "descriptors are contiguous");

bool is_lower_body(int marker) {
  const BodyModel& model = body_model();
  for (int m = marker; m != kBodyCenter; m = model.markers[m].parent) {
    const std::string& name = model.markers[m].name;
    if (name == "LFWT" || name == "RFWT" || name == "LBWT" || name == "RBWT") return true;
  }
  return false;
}

// The k smallest (squared distance, index) seen so far, in increasing order; a later candidate at an equal
// distance goes after the earlier ones, so ties keep the lower index first.
class TopK {
 public:
  explicit TopK(int k) : k_(static_cast<std::size_t>(k)) { best_.reserve(k_ + 1); }
  float worst() const {
    return best_.size() < k_ ? std::numeric_limits<float>::infinity() : best_.back().squared;
  }
  void offer(float squared, int index, bool mirrored) {
    if (!(squared < worst())) return;
    Entry e{squared, index, mirrored};
    auto at = std::upper_bound(best_.begin(), best_.end(), e,
                               [](const Entry& a, const Entry& b) { return a.squared < b.squared; });
    best_.insert(at, e);
    if (best_.size() > k_) best_.pop_back();
  }
  std::vector<PoseMatch> matches(double scale) const {
    std::vector<PoseMatch> out;
    out.reserve(best_.size());
    for (const Entry& e : best_)
      out.push_back({e.index, std::sqrt(static_cast<double>(e.squared)) / scale, e.mirrored});
    return out;
  }

 private:
  struct Entry {
    float squared;
    int index;
    bool mirrored;
  };
  std::size_t k_;
  std::vector<Entry> best_;
};

// Squared weighted distances of one candidate row to the query and (when given) its mirror image. The wasm
// build takes four values a step (f32x4); the native build the same sums in scalar.
// A row is abandoned (to_query and to_mirror left at least `worst`) as soon as both partial sums pass the
// k-th best so far, checked every kBlock values: most rows of a large archive stop before their end, and the
// rest of their values are never read (the scan is bound by memory, not arithmetic). Exact all the same.
constexpr int kBlock = 16;

template <typename T>
void row_distances(const T* row, int dim, const float* query, const float* mirrored, const float* weights,
                   float worst, float& to_query, float& to_mirror) {
  int d = 0;
#if defined(__wasm_simd128__)
  v128_t sum_q = wasm_f32x4_splat(0.f), sum_m = wasm_f32x4_splat(0.f);
  auto total = [](v128_t v) {
    return wasm_f32x4_extract_lane(v, 0) + wasm_f32x4_extract_lane(v, 1) + wasm_f32x4_extract_lane(v, 2) +
           wasm_f32x4_extract_lane(v, 3);
  };
  for (; d + 4 <= dim; d += 4) {
    if (d > 0 && d % kBlock == 0 && total(sum_q) >= worst && (!mirrored || total(sum_m) >= worst)) {
      to_query = to_mirror = worst;
      return;
    }
    v128_t value;
    if constexpr (sizeof(T) == 2) {
      value = wasm_f32x4_convert_i32x4(wasm_i32x4_load16x4(row + d));
    } else {
      value = wasm_v128_load(row + d);
    }
    const v128_t w = wasm_v128_load(weights + d);
    const v128_t dq = wasm_f32x4_sub(value, wasm_v128_load(query + d));
    sum_q = wasm_f32x4_add(sum_q, wasm_f32x4_mul(w, wasm_f32x4_mul(dq, dq)));
    if (mirrored) {
      const v128_t dm = wasm_f32x4_sub(value, wasm_v128_load(mirrored + d));
      sum_m = wasm_f32x4_add(sum_m, wasm_f32x4_mul(w, wasm_f32x4_mul(dm, dm)));
    }
  }
  to_query = total(sum_q);
  to_mirror = total(sum_m);
#else
  to_query = 0;
  to_mirror = 0;
#endif
  for (; d < dim; ++d) {
    if (d > 0 && d % kBlock == 0 && to_query >= worst && (!mirrored || to_mirror >= worst)) {
      to_query = to_mirror = worst;
      return;
    }
    const float value = static_cast<float>(row[d]);
    const float dq = value - query[d];
    to_query += weights[d] * dq * dq;
    if (mirrored) {
      const float dm = value - mirrored[d];
      to_mirror += weights[d] * dm * dm;
    }
  }
}

template <typename T>
std::vector<PoseMatch> search(const T* candidates, std::size_t count, int dim, const float* query,
                              const float* mirrored, const float* weights, int k, double scale) {
  if (k <= 0 || dim <= 0) return {};
  TopK best(k);
  for (std::size_t i = 0; i < count; ++i) {
    float to_query = 0, to_mirror = 0;
    row_distances(candidates + i * static_cast<std::size_t>(dim), dim, query, mirrored, weights, best.worst(),
                  to_query, to_mirror);
    if (mirrored && to_mirror < to_query)
      best.offer(to_mirror, static_cast<int>(i), true);
    else
      best.offer(to_query, static_cast<int>(i), false);
  }
  return best.matches(scale);
}

}  // namespace

std::vector<bool> pose_region_slots(PoseRegion region) {
  std::vector<bool> slots(kPoseDescriptorMarkers, true);
  if (region == PoseRegion::kWholeBody) return slots;
  const auto& markers = pose_descriptor_markers();
  for (int s = 0; s < kPoseDescriptorMarkers; ++s)
    slots[s] = is_lower_body(markers[s]) == (region == PoseRegion::kLowerBody);
  return slots;
}

std::vector<PoseMatch> nearest_vectors(const float* candidates, std::size_t count, int dim,
                                       const float* query, const float* mirrored, const float* weights,
                                       int k) {
  return search(candidates, count, dim, query, mirrored, weights, k, 1.0);
}

std::vector<PoseMatch> nearest_vectors(const std::int16_t* candidates, std::size_t count, int dim,
                                       const float* query, const float* mirrored, const float* weights, int k,
                                       double scale) {
  return search(candidates, count, dim, query, mirrored, weights, k, scale);
}

std::vector<PoseMatch> nearest_poses(const PoseDescriptor& query,
                                     const std::vector<PoseDescriptor>& candidates,
                                     const NearestPoseOptions& options) {
  const std::vector<bool> slots = pose_region_slots(options.region);
  std::vector<float> weights(kPoseDescriptorSize);
  for (int i = 0; i < kPoseDescriptorSize; ++i) weights[i] = slots[i / 3] ? 1.f : 0.f;
  const PoseDescriptor mirror = mirror_pose_descriptor(query);
  return nearest_vectors(candidates.empty() ? nullptr : candidates.front().data(), candidates.size(),
                         kPoseDescriptorSize, query.data(), options.mirror ? mirror.data() : nullptr,
                         weights.data(), options.k);
}

}  // namespace keypose
