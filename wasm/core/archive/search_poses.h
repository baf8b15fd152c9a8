// A pose search as the CLI (`keypose index search`) and the page (the binding searchPoses) run it: the query
// pose's search vector of the chosen kind (search_vector.h), its mirror image's when asked, the region's
// weights, and the exact brute-force scan of nearest_poses.h over the candidates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/archive/nearest_poses.h"
#include "core/archive/pose_descriptor.h"
#include "core/archive/search_vector.h"
#include "core/result.h"

namespace keypose {

struct PoseSearchOptions {
  int k = 10;
  bool mirror = false;  // a pose danced to the other side matches too
  PoseRegion region = PoseRegion::kWholeBody;
  // Measured on labelled dances (tests/accuracy/test_pose_search_on_labelled_dances.cpp).
  SearchVectorKind kind = SearchVectorKind::kPositions;
};

// candidates: count search vectors of options.kind (search_vector_size floats each), row after row.
std::vector<PoseMatch> search_poses(const float* candidates, std::size_t count, const PoseDescriptor& query,
                                    const PoseSearchOptions& options = {});

// candidates: count descriptor blobs' values (int16, value × kDescriptorBlobScale, 96 each, as the archive
// stores them); only the positions kind compares them without decoding (kInvalidArgument otherwise).
Result<std::vector<PoseMatch>> search_pose_blobs(const std::int16_t* candidates, std::size_t count,
                                                 const PoseDescriptor& query,
                                                 const PoseSearchOptions& options = {});

}  // namespace keypose
