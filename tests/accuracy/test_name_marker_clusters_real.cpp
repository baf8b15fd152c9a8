// Rigid segment clusters named back from where they are: a real OptiTrack Skeleton take (mocap36.c3d, 36
// markers in 17 numbered clusters) with its labels replaced by Channel101…, grouped and named as an
// unlabelled PhoeniX set would be, against the segments its labels say.
#include <cctype>
#include <cstdio>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "core/body/group_rigid_clusters.h"
#include "core/body/name_marker_clusters.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/read_take.h"
#include "support/test_data.h"

namespace keypose {
namespace {

// "Skeleton_LUArm2" → "LUARM"; the segment names name_marker_clusters gives.
std::string segment_of_label(const std::string& label) {
  static const std::map<std::string, std::string> kWords = {
      {"Hip", "PELVIS"}, {"Chest", "THORAX"}, {"Head", "HEAD"},  {"Shoulder", "SHOULDER"}, {"UArm", "UARM"},
      {"Hand", "HAND"},  {"Thigh", "THIGH"},  {"Shin", "SHANK"}, {"Foot", "FOOT"}};
  std::string base = label.substr(label.find('_') + 1);
  while (!base.empty() && std::isdigit(static_cast<unsigned char>(base.back()))) base.pop_back();
  std::string side;
  if (!kWords.count(base) && (base[0] == 'L' || base[0] == 'R')) side = base.substr(0, 1), base.erase(0, 1);
  const auto it = kWords.find(base);
  return it == kWords.end() ? "?" : side + it->second;
}

TEST(NameMarkerClustersReal, StrippedOptiTrackClustersAreNamedBackToTheirSegmentsPin) {
  KEYPOSE_REQUIRE_FILE(path, "conformance/mocap36.c3d");
  const auto bytes = testing::read_bytes(path);
  auto take = read_take(ByteView(bytes), "mocap36.c3d");
  ASSERT_TRUE(take) << take.error().message;
  const std::vector<std::string> truth = take->labels;
  for (int m = 0; m < take->marker_count(); ++m) take->labels[m] = "Channel" + std::to_string(101 + m);
  auto named = name_marker_clusters(*take, group_rigid_clusters(*take));
  ASSERT_TRUE(named) << named.error().message;
  int right = 0;
  for (int m = 0; m < take->marker_count(); ++m) {
    std::string given = named->take.labels[m];
    while (!given.empty() && std::isdigit(static_cast<unsigned char>(given.back()))) given.pop_back();
    const bool same = given == segment_of_label(truth[m]);
    right += same;
    if (!same) std::printf("  %s named %s\n", truth[m].c_str(), given.c_str());
  }
  std::printf("stripped mocap36: %d of %d markers named back to their segment, %d clusters named\n", right,
              take->marker_count(), named->segments);
  EXPECT_GE(right,
            34);  // measured 35 (Chest2 keeps its distance to the left shoulder's cluster and joins it)
  auto body = prepare_body_motion(*take);
  ASSERT_TRUE(body) << body.error().message;
  EXPECT_EQ(body->found.sum(), 33);
}

}  // namespace
}  // namespace keypose
