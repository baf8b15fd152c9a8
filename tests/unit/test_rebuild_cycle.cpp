// rebuild_cycle: one take's cycle rebuilt with the asked K' of both prototypes, equal to a direct rebuild
// with K' components (reconstruct_motion) and carrying the errors compare_prototypes reports for that K'.
#include "core/lowdim/rebuild_cycle.h"

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/lowdim/prepare_comparison.h"
#include "core/lowdim/reconstruct_motion.h"
#include "core/synth/synthesize_dance.h"
#include "support/test_data.h"

namespace keypose {
namespace {

std::vector<LowDimTake> demo_takes(int performers) {
  SynthOptions o;
  o.music = false;
  o.performers = performers;
  o.cycles = 3;
  auto dance = synthesize_dance(o);
  EXPECT_TRUE(dance.ok());
  std::vector<LowDimTake> takes;
  for (size_t p = 0; p < dance->performers.size(); ++p) {
    auto motion = prepare_body_motion(dance->performers[p]);
    EXPECT_TRUE(motion.ok());
    takes.push_back({dance->performers[p].subject,
                     motion->positions.cast<double>(),
                     dance->truth.performers[p].keypose_frames,
                     {}});
  }
  return takes;
}

TEST(RebuildCycle, EachAskedDimensionIsTheDirectRebuildWithThatManyComponents) {
  const auto takes = demo_takes(3);
  auto c = prepare_comparison(takes);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_TRUE(c->takes[1].by_dims.empty());
  const std::vector<int> dims = {5, 2, 2};  // any order, repeats allowed
  auto r = rebuild_cycle(*c, 1, dims);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r->keypose.size(), 3u);
  ASSERT_EQ(r->uniform.size(), 3u);
  for (size_t i = 0; i < dims.size(); ++i) {
    auto k = reconstruct_motion(c->keypose_prototype, c->takes[1].normalized, dims[i]);
    auto u = reconstruct_motion(c->uniform_prototype, c->takes[1].normalized, dims[i]);
    ASSERT_TRUE(k.ok() && u.ok());
    EXPECT_EIGEN_NEAR(r->keypose[i], k->rebuilt, 1e-9);
    EXPECT_EIGEN_NEAR(r->uniform[i], u->rebuilt, 1e-9);
  }
  EXPECT_EQ(r->errors[1].keypose.end_effector_accumulated_mm,
            r->errors[2].keypose.end_effector_accumulated_mm);
  EXPECT_LT(r->errors[0].keypose.end_effector_accumulated_mm,
            r->errors[1].keypose.end_effector_accumulated_mm);
}

TEST(RebuildCycle, ErrorsAreTheOnesComparePrototypesReportsAndNoFramesAreKeptWhenNotAsked) {
  const auto takes = demo_takes(2);
  auto full = compare_prototypes(takes);
  ASSERT_TRUE(full.ok()) << full.error().message;
  auto r = rebuild_cycle(*full, 0, {1, 3, 6}, false);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->keypose.empty() && r->uniform.empty());
  for (size_t i = 0; i < r->dims.size(); ++i) {
    const DimsErrors& e = full->takes[0].by_dims[r->dims[i] - 1];
    EXPECT_DOUBLE_EQ(r->errors[i].keypose.end_effector_accumulated_mm, e.keypose.end_effector_accumulated_mm);
    EXPECT_DOUBLE_EQ(r->errors[i].uniform.marker_mean_mm, e.uniform.marker_mean_mm);
    EXPECT_DOUBLE_EQ(r->errors[i].keypose_link_deviation, e.keypose_link_deviation);
  }
}

TEST(RebuildCycle, ATakeOrADimensionOutOfRangeIsRefusedNamingIt) {
  const auto takes = demo_takes(2);
  auto c = prepare_comparison(takes);
  ASSERT_TRUE(c.ok());
  auto take = rebuild_cycle(*c, 2, {1});
  ASSERT_FALSE(take.ok());
  EXPECT_EQ(take.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(take.error().message.find("take 2 is outside the comparison's 2 takes"), std::string::npos);
  auto dims = rebuild_cycle(*c, 0, {c->max_dims + 1});
  ASSERT_FALSE(dims.ok());
  EXPECT_NE(dims.error().message.find("is outside 1.." + std::to_string(c->max_dims)), std::string::npos);
  EXPECT_FALSE(rebuild_cycle(*c, 0, {}).ok());
}

}  // namespace
}  // namespace keypose
