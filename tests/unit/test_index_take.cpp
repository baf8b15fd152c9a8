#include "core/archive/index_take.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/synth/synthesize_dance.h"
#include "support/test_data.h"

namespace keypose {
namespace {

struct Demo {
  BodyMotion motion;
  SynthDance dance;
};

Demo demo() {
  SynthOptions o;
  o.performers = 1;
  o.cycles = 2;
  auto dance = synthesize_dance(o);
  EXPECT_TRUE(dance.ok());
  auto motion = prepare_body_motion(dance->performers.front());
  EXPECT_TRUE(motion.ok());
  return {*motion, *dance};
}

TEST(IndexTake, FindsTheDemosKeyposesOnItsMusicWithCountsAndDescriptors) {
  const Demo d = demo();
  auto index = index_take(d.motion, &d.dance.music, 0);
  ASSERT_TRUE(index.ok()) << index.error().message;
  EXPECT_EQ(index->beats.source, BeatSource::kMusic);
  const auto& truth = d.dance.truth.performers.front().keypose_times_s;
  // Each true keypose (the ready pose aside) has an indexed one within 0.1 s.
  int matched = 0;
  for (double t : truth)
    for (const auto& k : index->keyposes)
      if (std::abs(k.keypose.time_s - t) < 0.1) {
        ++matched;
        break;
      }
  EXPECT_GE(matched, static_cast<int>(truth.size()) - 1) << "of " << truth.size() << " true keyposes";
  for (const auto& k : index->keyposes) {
    EXPECT_GE(k.count, 1);
    EXPECT_LE(k.count, index->meter.beats_per_bar);
    EXPECT_GT(k.confidence, 0.0);
    EXPECT_LE(k.confidence, 1.0);
    EXPECT_EQ(k.descriptor, pose_descriptor(d.motion, k.keypose.frame, index->body_height_m));
    EXPECT_EQ(k.mirrored, mirror_pose_descriptor(k.descriptor));
  }
}

TEST(IndexTake, MusicStartingBeforeTheDanceKeepsTheBarsCounts) {
  // The same music heard from 2 s before the motion: the beats move by 2 s, and a keypose keeps its count.
  const Demo d = demo();
  AudioSignal earlier = d.dance.music;
  const auto lead = static_cast<std::size_t>(2 * earlier.sample_rate);
  earlier.samples.insert(earlier.samples.begin(), lead, 0.f);
  auto plain = index_take(d.motion, &d.dance.music, 0);
  auto shifted = index_take(d.motion, &earlier, 2.0);
  ASSERT_TRUE(plain.ok() && shifted.ok());
  ASSERT_EQ(plain->keyposes.size(), shifted->keyposes.size());
  for (std::size_t i = 0; i < plain->keyposes.size(); ++i) {
    EXPECT_EQ(plain->keyposes[i].keypose.frame, shifted->keyposes[i].keypose.frame);
    EXPECT_EQ(plain->keyposes[i].count, shifted->keyposes[i].count);
  }
}

TEST(IndexTake, WithoutMusicTheBeatsComeFromTheMotion) {
  const Demo d = demo();
  auto index = index_take(d.motion, nullptr, 0);
  ASSERT_TRUE(index.ok()) << index.error().message;
  EXPECT_EQ(index->beats.source, BeatSource::kMotion);
  EXPECT_FALSE(index->keyposes.empty());
}

TEST(IndexTake, AStillTakeWithoutMusicIsIndexedWithoutKeyposesSayingWhy) {
  BodyMotion still = demo().motion;
  for (int f = 1; f < still.positions.rows(); ++f) still.positions.row(f) = still.positions.row(0);
  auto index = index_take(still, nullptr, 0);
  ASSERT_TRUE(index.ok()) << index.error().message;
  EXPECT_TRUE(index->keyposes.empty());
  EXPECT_TRUE(index->beats.times_s.empty());
  EXPECT_EQ(index->no_beats.rfind("no beat found in the motion", 0), 0u) << index->no_beats;
}

TEST(IndexTake, OptimalMethodGivesTheCountAsked) {
  const Demo d = demo();
  TakeIndexOptions options;
  options.keyposes.method = KeyposeMethod::kOptimal;
  options.keyposes.optimal.count = 5;
  options.keyposes.optimal.budget_mm = 0;
  auto index = index_take(d.motion, &d.dance.music, 0, options);
  ASSERT_TRUE(index.ok()) << index.error().message;
  EXPECT_EQ(index->keyposes.size(), 5u);
  for (const auto& k : index->keyposes) EXPECT_EQ(k.keypose.source, KeyposeSource::kOptimal);
}

}  // namespace
}  // namespace keypose
