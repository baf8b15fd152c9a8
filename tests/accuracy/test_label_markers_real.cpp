// Labelling unlabelled markers by their places on the body, measured on real labelled files: each Vicon
// 41-marker and Plug-in Gait take of ../shared/data has its labels stripped (Channel1…N, shuffled), is
// labelled by label_markers_by_geometry, and scored against its own names: the share of the body markers the
// file names that get their own marker back, and how many wrong ones were given with high confidence.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/body_model.h"
#include "core/body/label_markers_by_geometry.h"
#include "core/body/map_markers_to_body.h"
#include "core/io/read_take.h"
#include "support/test_data.h"

namespace keypose {
namespace {

namespace fs = std::filesystem;

struct Score {
  int named = 0;           // body markers the file names
  int right = 0;           // of them, labelled with their own marker
  int sure_wrong = 0;      // labelled with another marker, agreed by at least 60 % of the frames
};

Score strip_and_label(const Take& take, unsigned seed) {
  const int n = take.marker_count();
  std::vector<int> order(n);  // channel c is the file's marker order[c]
  for (int m = 0; m < n; ++m) order[m] = m;
  std::mt19937 random(seed);
  std::shuffle(order.begin(), order.end(), random);
  Take stripped;
  stripped.fps = take.fps;
  stripped.format = take.format;
  stripped.positions.resize(take.positions.rows(), 3 * n);
  stripped.valid.resize(take.positions.rows(), n);
  for (int c = 0; c < n; ++c) {
    stripped.labels.push_back("Channel" + std::to_string(c + 1));
    stripped.positions.middleCols(3 * c, 3) = take.positions.middleCols(3 * order[c], 3);
    stripped.valid.col(c) = take.valid.rows() == take.positions.rows()
                                ? ValidityRX(take.valid.col(order[c]))
                                : ValidityRX::Ones(take.positions.rows(), 1);
  }
  Score s;
  auto labels = label_markers_by_geometry(stripped);
  for (int b = 0; b < kBodyMarkerCount; ++b) {
    int own = -1;
    for (int m = 0; m < n; ++m)
      if (body_marker_for_label(take.labels[m]) == b) own = m;
    if (own < 0) continue;
    ++s.named;
    if (!labels) continue;
    const int got = labels->marker[b] >= 0 ? order[labels->marker[b]] : -1;
    s.right += got == own;
    s.sure_wrong += got >= 0 && got != own && labels->confidence[b] >= 0.6;
  }
  return s;
}

TEST(LabelMarkersReal, StrippedLabelledFilesGetTheirOwnMarkersBackPin) {
  KEYPOSE_REQUIRE_FILE(readme, "README.md");
  const fs::path root = fs::path(readme).parent_path();
  std::vector<fs::path> files;
  for (const char* dir : {"choreonet/c3d", "hdm05-cmu", "conformance"})
    for (const auto& e : fs::directory_iterator(root / dir))
      if (e.path().extension() == ".c3d" || e.path().extension() == ".trc") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  int named = 0, right = 0, sure_wrong = 0, scored = 0;
  double worst = 1;
  for (const auto& path : files) {
    auto take = read_take(testing::read_bytes(path.string()), path.filename().string());
    if (!take || count_body_markers(take->labels) < 25) continue;
    const Score s = strip_and_label(*take, 17);
    const double share = s.named ? static_cast<double>(s.right) / s.named : 0;
    std::printf("label by geometry: %-34s %2d of %2d named body markers right (%.0f %%), %d wrong with high "
                "confidence\n",
                path.filename().string().c_str(), s.right, s.named, 100 * share, s.sure_wrong);
    named += s.named, right += s.right, sure_wrong += s.sure_wrong, ++scored;
    worst = std::min(worst, share);
  }
  ASSERT_GT(scored, 0) << "no labelled marker file found";
  const double share = static_cast<double>(right) / named;
  std::printf("label by geometry: %d files, %d of %d body markers right (%.1f %%), worst file %.0f %%, %d wrong "
              "with high confidence\n",
              scored, right, named, 100 * share, 100 * worst, sure_wrong);
  EXPECT_GE(share, 0.9);
}

}  // namespace
}  // namespace keypose
