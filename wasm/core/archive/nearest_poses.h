// The k poses of an archive nearest to a query pose (the pose index's search, issue 24): L2 distance between
// search vectors (search_vector.h: the pose descriptor's positions or its relational features), over the
// whole body or the upper or lower half, optionally also against the query's mirror image so a pose danced
// to the other side is found. Exact brute force over one contiguous block of candidates (float32 or the
// archive's int16 blobs), written so the compiler's SIMD (-msimd128 in the wasm core) does the inner loop.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/archive/pose_descriptor.h"

namespace keypose {

enum class PoseRegion {
  kWholeBody,
  kUpperBody,  // head, trunk (C7, T10, CLAV, STRN), shoulders, arms and hands
  kLowerBody,  // the four waist markers, legs and feet
};

struct NearestPoseOptions {
  int k = 10;           // at most this many matches (fewer when there are fewer candidates)
  bool mirror = false;  // also compare the query's mirror image; a match's distance is the smaller one
  PoseRegion region = PoseRegion::kWholeBody;
};

struct PoseMatch {
  int index = 0;          // into the candidates
  double distance = 0;    // L2 over the region's coordinates, body heights
  bool mirrored = false;  // the query's mirror image was the nearer
};

// Whether each descriptor slot belongs to the region (by the body model's hierarchy: a slot is lower body
// when it is a waist marker or hangs from one).
std::vector<bool> pose_region_slots(PoseRegion region);

// Matches in increasing distance (ties: the lower index first). k ≤ 0 gives none.
std::vector<PoseMatch> nearest_poses(const PoseDescriptor& query,
                                     const std::vector<PoseDescriptor>& candidates,
                                     const NearestPoseOptions& options = {});

// The search over a block of `count` candidates of `dim` values each, row after row. query and mirrored
// (nullptr: no mirror search) are dim floats in the candidates' unit; weights (dim, e.g. a region's 0/1
// mask) scale each squared difference. For int16 candidates the query is in the same int16 units (value ×
// scale) and the distances come back divided by scale. k as above.
std::vector<PoseMatch> nearest_vectors(const float* candidates, std::size_t count, int dim,
                                       const float* query, const float* mirrored, const float* weights,
                                       int k);
std::vector<PoseMatch> nearest_vectors(const std::int16_t* candidates, std::size_t count, int dim,
                                       const float* query, const float* mirrored, const float* weights, int k,
                                       double scale);

}  // namespace keypose
