// A dance video given to the readers (the CLI's `keypose inspect clip.webm`) is refused with a message that
// says the video path is the app's, whether the video is known by its bytes or by its name.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/io/read_take.h"

namespace keypose {
namespace {

TEST(ReadTakeVideo, WebMByItsHeaderIsTheAppsWhateverTheName) {
  const std::vector<std::uint8_t> webm = {0x1A, 0x45, 0xDF, 0xA3, 0x9F, 0x42, 0x86, 0x81, 0x01};
  const auto take = read_take(webm, "dance.bin");
  ASSERT_FALSE(take.ok());
  EXPECT_EQ(take.error().code, ErrorCode::kUnsupportedFormat);
  EXPECT_NE(take.error().message.find("video"), std::string::npos) << take.error().message;
  EXPECT_NE(take.error().message.find("by the app"), std::string::npos) << take.error().message;
}

TEST(ReadTakeVideo, Mp4ByItsFtypBoxAndAnMp4ByItsNameAreTheApps) {
  const std::vector<std::uint8_t> mp4 = {0, 0, 0, 0x18, 'f', 't', 'y', 'p', 'i', 's', 'o', 'm'};
  EXPECT_NE(read_take(mp4, "clip").error().message.find("by the app"), std::string::npos);
  const std::vector<std::uint8_t> junk = {'n', 'o', 't', ' ', 'a', ' ', 'v', 'i', 'd', 'e', 'o'};
  EXPECT_NE(read_take(junk, "clip.MP4").error().message.find("by the app"), std::string::npos);
}

TEST(ReadTakeVideo, AMotionFileIsStillReadAsMotion) {
  const std::string json = R"({"format": "keypose-joints", "fps": 5, "unit": "m", "up": "y", "names": ["a"],
                               "frames": [[0, 1, 0], [0, 1.1, 0]]})";
  const std::vector<std::uint8_t> bytes(json.begin(), json.end());
  const auto take = read_take(bytes, "from-video.json");
  ASSERT_TRUE(take.ok()) << take.error().message;
  EXPECT_EQ(take->frame_count(), 2);
}

}  // namespace
}  // namespace keypose
