#include "core/rhythm/count_beats.h"

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(CountBeats, WaltzFromTheFirstBeatCountsOneTwoThree) {
  auto c = count_beats(7, 3, 0);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->bars, (std::vector<int>{1, 1, 1, 2, 2, 2, 3}));
  EXPECT_EQ(c->counts, (std::vector<int>{1, 2, 3, 1, 2, 3, 1}));
}

TEST(CountBeats, BeatsBeforeTheFirstDownbeatAreAPickupInBarZero) {
  auto c = count_beats(6, 4, 2);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->bars, (std::vector<int>{0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(c->counts, (std::vector<int>{3, 4, 1, 2, 3, 4}));
}

TEST(CountBeats, EveryDownbeatStartsTheNextBar) {
  auto c = count_beats(40, 3, 1);
  ASSERT_TRUE(c.ok());
  for (int i = 1; i < 40; ++i) {
    if (c->counts[i] == 1)
      EXPECT_EQ(c->bars[i], c->bars[i - 1] + 1) << i;
    else
      EXPECT_EQ(c->bars[i], c->bars[i - 1]) << i;
  }
}

TEST(CountBeats, NoBeatsGiveEmptyCounts) {
  auto c = count_beats(0, 4, 0);
  ASSERT_TRUE(c.ok());
  EXPECT_TRUE(c->bars.empty());
  EXPECT_TRUE(c->counts.empty());
}

TEST(CountBeats, APhaseOutsideTheBarIsAClearError) {
  auto c = count_beats(8, 3, 3);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(c.error().message.find("phase"), std::string::npos);
  EXPECT_FALSE(count_beats(8, 0, 0).ok());
  EXPECT_FALSE(count_beats(-1, 4, 0).ok());
}

}  // namespace
}  // namespace keypose
