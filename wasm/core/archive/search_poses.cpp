#include "core/archive/search_poses.h"

#include "core/archive/descriptor_blob.h"

namespace keypose {

std::vector<PoseMatch> search_poses(const float* candidates, std::size_t count, const PoseDescriptor& query,
                                    const PoseSearchOptions& options) {
  const std::vector<float> v = search_vector(options.kind, query);
  const std::vector<float> m = search_vector(options.kind, mirror_pose_descriptor(query));
  const std::vector<float> weights = search_vector_weights(options.kind, options.region);
  return nearest_vectors(candidates, count, search_vector_size(options.kind), v.data(),
                         options.mirror ? m.data() : nullptr, weights.data(), options.k);
}

Result<std::vector<PoseMatch>> search_pose_blobs(const std::int16_t* candidates, std::size_t count,
                                                 const PoseDescriptor& query,
                                                 const PoseSearchOptions& options) {
  if (options.kind != SearchVectorKind::kPositions)
    return make_error(ErrorCode::kInvalidArgument, std::string("int16 descriptor blobs are positions; the ") +
                                                       search_vector_kind_name(options.kind) +
                                                       " kind needs float32 search vectors");
  std::vector<float> v(query.begin(), query.end());
  const PoseDescriptor mirror = mirror_pose_descriptor(query);
  std::vector<float> m(mirror.begin(), mirror.end());
  for (int i = 0; i < kPoseDescriptorSize; ++i) {
    v[i] *= static_cast<float>(kDescriptorBlobScale);
    m[i] *= static_cast<float>(kDescriptorBlobScale);
  }
  const std::vector<float> weights = search_vector_weights(options.kind, options.region);
  return nearest_vectors(candidates, count, kPoseDescriptorSize, v.data(),
                         options.mirror ? m.data() : nullptr, weights.data(), options.k,
                         kDescriptorBlobScale);
}

}  // namespace keypose
