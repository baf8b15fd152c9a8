#include "core/rhythm/read_beat_annotations.h"

#include <gtest/gtest.h>

#include "core/io/bytes.h"
#include "support/test_data.h"

namespace keypose {
namespace {

TEST(ReadBeatAnnotations, FirstColumnSecondsCommentsAndBlankLinesSkipped) {
  const auto beats =
      read_beat_annotations("# manually annotated\n0.0913\t1\n0.7997 2\n\n  1.4806,3\r\n2.1478  # four\n");
  ASSERT_TRUE(beats.ok()) << beats.error().message;
  ASSERT_EQ(beats->size(), 4u);
  EXPECT_DOUBLE_EQ((*beats)[0], 0.0913);
  EXPECT_DOUBLE_EQ((*beats)[2], 1.4806);
  EXPECT_DOUBLE_EQ((*beats)[3], 2.1478);
  EXPECT_TRUE(read_beat_annotations("").value().empty());
  EXPECT_DOUBLE_EQ(read_beat_annotations("8.553000000000000114e+01").value()[0], 85.53);  // exponent form
}

TEST(ReadBeatAnnotations, NamesTheLineOfABadOrDecreasingTime) {
  const auto bad = read_beat_annotations("0.5 1\n1.0 2\nabc 3\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kMalformedFile);
  EXPECT_NE(bad.error().message.find("line 3"), std::string::npos) << bad.error().message;
  const auto back = read_beat_annotations("0.5\n1.0\n0.9\n");
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.error().message.find("line 3"), std::string::npos) << back.error().message;
  EXPECT_FALSE(read_beat_annotations("-1.0\n").ok());
  EXPECT_FALSE(read_beat_annotations("1.0x 2\n").ok());
}

TEST(ReadBeatAnnotations, ReadsTheRealAnnotationFiles) {
  KEYPOSE_REQUIRE_FILE(waltz, "beats/ballroom_Waltz_Media-105901.beats");
  KEYPOSE_REQUIRE_FILE(madmom, "beats/madmom/sample.beats");
  const auto w = read_beat_annotations(ByteView(testing::read_bytes(waltz)).text());
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_EQ(w->size(), 40u);  // SOURCE.txt: 40 beats
  EXPECT_DOUBLE_EQ(w->front(), 1.86);
  const auto m = read_beat_annotations(ByteView(testing::read_bytes(madmom)).text());
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->size(), 4u);
  EXPECT_DOUBLE_EQ((*m)[3], 2.1478);
}

}  // namespace
}  // namespace keypose
