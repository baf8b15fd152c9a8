// The search vectors (core/archive/search_vector.h) and the flat scan (core/archive/nearest_poses.h) the
// archive's search runs on: relational features that read the pose as a person would, sides that swap in the
// mirror image, and a scan that is exact (the same k as a plain loop) for float32 and int16 blobs alike.
#include "core/archive/search_vector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "core/archive/descriptor_blob.h"
#include "core/archive/search_poses.h"
#include "core/body/body_model.h"
#include "core/body/prepare_body_motion.h"
#include "core/synth/synthesize_dance.h"

namespace keypose {
namespace {

constexpr int kTrunk = 5, kArm = 9, kLeftArm = kTrunk, kRightArm = kTrunk + kArm;
constexpr int kLeftLeg = kRightArm + kArm + 2, kLeg = 8, kRightLeg = kLeftLeg + kLeg;

std::vector<PoseDescriptor> demo_descriptors() {
  SynthOptions o;
  o.performers = 1;
  o.cycles = 1;
  auto dance = synthesize_dance(o);
  EXPECT_TRUE(dance.ok());
  auto motion = prepare_body_motion(dance->performers.front());
  EXPECT_TRUE(motion.ok());
  std::vector<PoseDescriptor> out;
  for (int f = 0; f < motion->positions.rows(); f += 7)
    out.push_back(pose_descriptor(*motion, f, pose_descriptor_body_height(*motion)));
  return out;
}

int slot_of(const char* name) {
  const auto& markers = pose_descriptor_markers();
  const int m = body_model().index_of(name);
  return static_cast<int>(std::find(markers.begin(), markers.end(), m) - markers.begin());
}

TEST(SearchVector, RelationalVectorIsFortyFiveRelationsAndZeroPaddingToAMultipleOfFour) {
  EXPECT_EQ(search_vector_size(SearchVectorKind::kRelational), 48);
  EXPECT_EQ(search_vector_size(SearchVectorKind::kPositions), kPoseDescriptorSize);
  for (const PoseDescriptor& d : demo_descriptors()) {
    const auto v = search_vector(SearchVectorKind::kRelational, d);
    ASSERT_EQ(v.size(), 48u);
    EXPECT_EQ(v[45], 0.f);
    EXPECT_EQ(v[47], 0.f);
    EXPECT_NE(v[44], 0.f);  // the last relation: the head's height over the feet
  }
}

TEST(SearchVector, HandAboveHeadIsPositiveOnlyWhenTheLeftWristIsRaisedAboveTheHead) {
  PoseDescriptor d = demo_descriptors().front();
  const float before = search_vector(SearchVectorKind::kRelational, d)[kLeftArm];
  EXPECT_LT(before, 0.f);  // the demo's first pose: hands below the head
  for (const char* name : {"LWRA", "LWRB"}) d[3 * slot_of(name) + 2] = 0.9f;  // wrists at 0.9 body heights up
  EXPECT_GT(search_vector(SearchVectorKind::kRelational, d)[kLeftArm], 0.f);
  EXPECT_LT(search_vector(SearchVectorKind::kRelational, d)[kRightArm], 0.f);  // the right hand stays down
}

TEST(SearchVector, MirrorImageSwapsTheLeftAndRightLimbsRelations) {
  for (const PoseDescriptor& d : demo_descriptors()) {
    const auto v = search_vector(SearchVectorKind::kRelational, d);
    const auto m = search_vector(SearchVectorKind::kRelational, mirror_pose_descriptor(d));
    for (int i = 0; i < kArm; ++i) {
      EXPECT_NEAR(m[kLeftArm + i], v[kRightArm + i], 1e-5) << "arm relation " << i;
      EXPECT_NEAR(m[kRightArm + i], v[kLeftArm + i], 1e-5) << "arm relation " << i;
    }
    for (int i = 0; i < kLeg; ++i)
      EXPECT_NEAR(m[kLeftLeg + i], v[kRightLeg + i], 1e-5) << "leg relation " << i;
  }
}

TEST(SearchVector, RegionWeightsSplitTheRelationsBetweenUpperAndLowerBody) {
  const auto upper = search_vector_weights(SearchVectorKind::kRelational, PoseRegion::kUpperBody);
  const auto lower = search_vector_weights(SearchVectorKind::kRelational, PoseRegion::kLowerBody);
  const auto whole = search_vector_weights(SearchVectorKind::kRelational, PoseRegion::kWholeBody);
  EXPECT_EQ(std::accumulate(whole.begin(), whole.end(), 0.f), 45.f);
  EXPECT_EQ(
      std::accumulate(upper.begin(), upper.end(), 0.f) + std::accumulate(lower.begin(), lower.end(), 0.f),
      45.f);
  EXPECT_EQ(upper[kLeftArm], 1.f);
  EXPECT_EQ(lower[kLeftArm], 0.f);
  EXPECT_EQ(lower[kLeftLeg], 1.f);
}

// The scan against a plain loop over every candidate: the same k indices and distances, mirror included.
TEST(NearestVectors, EarlyAbandonedScanFindsTheSameKAsAFullLoopForFloatAndInt16) {
  std::mt19937 random(3);
  std::uniform_real_distribution<float> value(-0.9f, 0.9f);
  const int count = 5000, k = 10;
  std::vector<float> floats(static_cast<std::size_t>(count) * kPoseDescriptorSize);
  for (float& v : floats) v = value(random);
  std::vector<std::int16_t> blobs(floats.size());
  for (std::size_t i = 0; i < floats.size(); ++i)
    blobs[i] = static_cast<std::int16_t>(std::lround(floats[i] * kDescriptorBlobScale));
  PoseDescriptor query{};
  for (float& v : query) v = value(random);
  const PoseDescriptor mirror = mirror_pose_descriptor(query);
  PoseSearchOptions options;
  options.k = k;
  options.mirror = true;
  for (bool int16 : {false, true}) {
    std::vector<std::pair<double, int>> all;
    for (int i = 0; i < count; ++i) {
      double to_query = 0, to_mirror = 0;
      for (int d = 0; d < kPoseDescriptorSize; ++d) {
        const double c = int16 ? blobs[i * kPoseDescriptorSize + d] / kDescriptorBlobScale
                               : floats[i * kPoseDescriptorSize + d];
        to_query += (c - query[d]) * (c - query[d]);
        to_mirror += (c - mirror[d]) * (c - mirror[d]);
      }
      all.push_back({std::sqrt(std::min(to_query, to_mirror)), i});
    }
    std::sort(all.begin(), all.end());
    const std::vector<PoseMatch> found = int16 ? *search_pose_blobs(blobs.data(), count, query, options)
                                               : search_poses(floats.data(), count, query, options);
    ASSERT_EQ(found.size(), static_cast<std::size_t>(k));
    for (int j = 0; j < k; ++j) {
      EXPECT_EQ(found[j].index, all[j].second) << (int16 ? "int16 " : "float ") << j;
      EXPECT_NEAR(found[j].distance, all[j].first, 1e-4);
    }
  }
}

TEST(NearestVectors, Int16BlobsRefuseTheRelationalKindSayingWhy) {
  std::vector<std::int16_t> blobs(kPoseDescriptorSize, 0);
  PoseSearchOptions options;
  options.kind = SearchVectorKind::kRelational;
  auto r = search_pose_blobs(blobs.data(), 1, PoseDescriptor{}, options);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("relational kind needs float32"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace keypose
