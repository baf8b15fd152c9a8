#include "core/lowdim/sample_poses.h"

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(SamplePoses, KeyposesOfOneCycleOnly) {
  const std::vector<int> keyposes = {10, 30, 50, 70, 90, 110};
  EXPECT_EQ(keypose_frames_in_cycle(keyposes, {30, 90}), (std::vector<int>{30, 50, 70}));
  EXPECT_TRUE(keypose_frames_in_cycle(keyposes, {111, 200}).empty());
}

TEST(SamplePoses, UniformFramesAreEquallySpacedWithThePhaseAsOffset) {
  const CycleRange cycle{100, 180};  // 80 frames, 4 samples: interval 20
  EXPECT_EQ(uniform_frames_in_cycle(cycle, 4, 0.0), (std::vector<int>{100, 120, 140, 160}));
  EXPECT_EQ(uniform_frames_in_cycle(cycle, 4, 0.5), (std::vector<int>{110, 130, 150, 170}));
  EXPECT_EQ(uniform_frames_in_cycle(cycle, 4, 0.25), (std::vector<int>{105, 125, 145, 165}));
  // Uneven lengths round down and stay inside the cycle.
  const std::vector<int> odd = uniform_frames_in_cycle({0, 10}, 3, 0.9);
  EXPECT_EQ(odd, (std::vector<int>{3, 6, 9}));
  EXPECT_TRUE(uniform_frames_in_cycle(cycle, 0).empty());
}

TEST(SamplePoses, GatherTakesTheRowsRelativeToTheFirstFrame) {
  MatrixRX positions(5, 3);
  for (int r = 0; r < 5; ++r) positions.row(r).setConstant(r);
  const MatrixRX poses = gather_poses(positions, {102, 104, 100}, 100);
  ASSERT_EQ(poses.rows(), 3);
  EXPECT_EQ(poses(0, 0), 2);
  EXPECT_EQ(poses(1, 2), 4);
  EXPECT_EQ(poses(2, 1), 0);
}

}  // namespace
}  // namespace keypose
