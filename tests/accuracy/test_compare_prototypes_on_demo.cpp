// The experiment of dissertation 3.4-3.5 on the built-in demo (8 performers, 4 cycles of 8 keyposes): the
// keypose-based eigen prototype rebuilds the performers' cycles better than the uniform-sampling one.
#include "core/lowdim/compare_prototypes.h"

#include <algorithm>
#include <cstdio>
#include <ctime>

#include <gtest/gtest.h>

#include "core/body/body_model.h"
#include "core/body/prepare_body_motion.h"
#include "core/lowdim/reconstruct_motion.h"
#include "core/lowdim/sample_poses.h"
#include "core/synth/synthesize_dance.h"

namespace keypose {
namespace {

std::vector<LowDimTake> demo_takes() {
  SynthOptions o;
  o.music = false;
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

void print_table(const PrototypeComparison& c, const char* title) {
  std::printf("%s: end-effector error accumulated over the cycle, mm (keypose / uniform)\n", title);
  std::printf("%-12s", "take");
  for (int k = 1; k <= c.max_dims; ++k) std::printf("         K=%d        ", k);
  std::printf("\n");
  for (const TakeComparison& t : c.takes) {
    std::printf("%-12s", t.name.c_str());
    for (const DimsErrors& e : t.by_dims)
      std::printf(" %8.0f /%8.0f ", e.keypose.end_effector_accumulated_mm,
                  e.uniform.end_effector_accumulated_mm);
    std::printf("\n");
  }
  std::printf("%-12s", "total");
  for (int k = 0; k < c.max_dims; ++k)
    std::printf(" %8.0f /%8.0f ", c.keypose_total_mm[k], c.uniform_total_mm[k]);
  std::printf("\n%-12s", "rho");
  for (int k = 0; k < c.max_dims; ++k) std::printf("  %7.4f / %7.4f ", c.rho_keypose[k], c.rho_uniform[k]);
  std::printf("\n%-12s", "marker mm");
  for (int k = 0; k < c.max_dims; ++k) {
    double mk = 0, mu = 0;
    for (const TakeComparison& t : c.takes) {
      mk += t.by_dims[k].keypose.marker_mean_mm / c.takes.size();
      mu += t.by_dims[k].uniform.marker_mean_mm / c.takes.size();
    }
    std::printf("  %7.2f / %7.2f ", mk, mu);
  }
  std::printf("\n%-12s", "link dev");
  for (int k = 0; k < c.max_dims; ++k) {
    double mk = 0, mu = 0;
    for (const TakeComparison& t : c.takes) {
      mk += t.by_dims[k].keypose_link_deviation / c.takes.size();
      mu += t.by_dims[k].uniform_link_deviation / c.takes.size();
    }
    std::printf("  %7.4f / %7.4f ", mk, mu);
  }
  std::printf("\n");
}

class DemoPrototypes : public ::testing::TestWithParam<PrototypeApproach> {};

TEST_P(DemoPrototypes, KeyposePrototypeRebuildsBetterInTotalFromTwoDimensions) {
  const std::vector<LowDimTake> takes = demo_takes();
  LowDimOptions options;
  options.approach = GetParam();
  options.max_dims = 6;
  auto result = compare_prototypes(takes, options);
  ASSERT_TRUE(result.ok()) << result.error().message;
  const PrototypeComparison& c = *result;
  print_table(c, GetParam() == PrototypeApproach::kJoint ? "approach 1" : "approach 2");
  ASSERT_EQ(c.max_dims, 6);
  ASSERT_EQ(c.takes.size(), 8u);
  for (const TakeComparison& t : c.takes) {
    EXPECT_EQ(t.cycle_period, 8) << t.name;
    EXPECT_EQ(t.keypose_frames.size(), 8u) << t.name;
  }
  // With the uniform grid midway between keyposes (the default phase 0.5), the keypose prototype rebuilds the
  // performers better in total for K' = 2..6 and nearly every performer at K' = 5.
  for (int k = 1; k < c.max_dims; ++k)
    EXPECT_LT(c.keypose_total_mm[k], c.uniform_total_mm[k]) << "K' = " << k + 1;
  int better = 0;
  for (const TakeComparison& t : c.takes)
    better +=
        t.by_dims[4].keypose.end_effector_accumulated_mm < t.by_dims[4].uniform.end_effector_accumulated_mm;
  EXPECT_GE(better, 7) << "performers rebuilt better by the keypose prototype at K' = 5";
  // More dimensions rebuild better (the cycles are not the training poses, but contain them).
  for (int k = 1; k < c.max_dims; ++k) EXPECT_LT(c.keypose_total_mm[k], c.keypose_total_mm[k - 1]);
  for (int k = 1; k < c.max_dims; ++k) EXPECT_GE(c.rho_keypose[k], c.rho_keypose[k - 1]);
}

INSTANTIATE_TEST_SUITE_P(Approaches, DemoPrototypes,
                         ::testing::Values(PrototypeApproach::kJoint, PrototypeApproach::kPerAxis));

// The uniform grid's phase: at phase 0 it starts on the cycle's first keypose and, because the demo's
// keyposes are evenly spaced in time, lands on (nearly) every keypose: the two prototypes then nearly
// coincide.
TEST(DemoPrototypes, UniformGridAtPhaseZeroSamplesTheKeyposesThemselves) {
  const std::vector<LowDimTake> takes = demo_takes();
  LowDimOptions options;
  options.uniform_phase = 0;
  auto c = compare_prototypes(takes, options);
  ASSERT_TRUE(c.ok()) << c.error().message;
  for (const TakeComparison& t : c->takes)
    for (size_t i = 0; i < t.keypose_frames.size(); ++i)
      EXPECT_LE(std::abs(t.keypose_frames[i] - t.uniform_frames[i]), 3) << t.name << " keypose " << i;
  const double k3 = c->keypose_total_mm[2], u3 = c->uniform_total_mm[2];
  EXPECT_LT(std::abs(k3 - u3), 0.1 * k3);
  std::printf("phase 0: K'=3 keypose %.0f mm, uniform %.0f mm\n", k3, u3);
  for (double phase : {0.25, 0.5, 0.75}) {
    options.uniform_phase = phase;
    auto p = compare_prototypes(takes, options);
    ASSERT_TRUE(p.ok());
    std::printf("phase %.2f: K'=3 keypose %.0f mm, uniform %.0f mm\n", phase, p->keypose_total_mm[2],
                p->uniform_total_mm[2]);
  }
}

}  // namespace
}  // namespace keypose
