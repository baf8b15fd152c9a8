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
  int named = 0;       // body markers the file names
  int right = 0;       // of them, labelled with their own marker
  int sure_wrong = 0;  // labelled with another marker, agreed by kGeometricAgreed of the frames
  int agreed = 0;      // body markers agreed by kGeometricAgreed of the frames (the app's gate counts these)
  int agreed_right = 0;  // of them, right
};

// Plug-in Gait files also store the model's outputs as points: segment axes (PELO, LFEA: a segment's three
// letters and O/A/L/P) and joint angles (LHipAngles). A raw unlabelled capture has only the markers.
bool modelled_output(const std::string& label) {
  const std::string name = label.substr(label.rfind(':') == std::string::npos ? 0 : label.rfind(':') + 1);
  if (name.find("Angle") != std::string::npos) return true;
  static const char* segments[] = {"PEL", "LFE", "RFE", "LTI", "RTI", "LFO", "RFO", "LTO", "RTO", "HED",
                                   "TRX", "LCL", "RCL", "LHU", "RHU", "LRA", "RRA", "LHN", "RHN"};
  if (name.size() != 4 || std::string("OALP").find(name[3]) == std::string::npos) return false;
  for (const char* s : segments)
    if (name.compare(0, 3, s) == 0) return true;
  return false;
}

Score strip_and_label(const Take& take, unsigned seed) {
  std::vector<int> order;  // channel c is the file's marker order[c]
  for (int m = 0; m < take.marker_count(); ++m)
    if (!modelled_output(take.labels[m])) order.push_back(m);
  const int n = static_cast<int>(order.size());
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
    for (int m : order)
      if (body_marker_for_label(take.labels[m]) == b) own = m;
    if (own < 0) continue;
    ++s.named;
    if (!labels) continue;
    const int got = labels->marker[b] >= 0 ? order[labels->marker[b]] : -1;
    s.right += got == own;
    s.sure_wrong += got >= 0 && got != own && labels->confidence[b] >= kGeometricAgreed;
    s.agreed += labels->confidence[b] >= kGeometricAgreed;  // (of the body markers the file names)
    s.agreed_right += labels->confidence[b] >= kGeometricAgreed && got == own;
  }
  return s;
}

TEST(LabelMarkersReal, StrippedLabelledFilesGetMostOfTheirOwnMarkersBackPin) {
  KEYPOSE_REQUIRE_FILE(readme, "README.md");
  const fs::path root = fs::path(readme).parent_path();
  std::vector<fs::path> files;
  for (const char* dir : {"choreonet/c3d", "hdm05-cmu", "conformance"})
    for (const auto& e : fs::directory_iterator(root / dir))
      if (e.path().extension() == ".c3d" || e.path().extension() == ".trc") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  int named = 0, right = 0, sure_wrong = 0, scored = 0, trusted = 0, trusted_named = 0, trusted_right = 0;
  double worst = 1;
  for (const auto& path : files) {
    auto take = read_take(testing::read_bytes(path.string()), path.filename().string());
    if (!take || count_body_markers(take->labels) < 25) continue;
    const Score s = strip_and_label(*take, 17);
    const double share = s.named ? static_cast<double>(s.right) / s.named : 0;
    std::printf(
        "label by geometry: %-34s %2d of %2d named body markers right (%.0f %%), %d wrong with high "
        "confidence; %d agreed, %d of them right\n",
        path.filename().string().c_str(), s.right, s.named, 100 * share, s.sure_wrong, s.agreed,
        s.agreed_right);
    named += s.named, right += s.right, sure_wrong += s.sure_wrong, ++scored;
    if (s.agreed >= kGeometricTrusted) ++trusted, trusted_named += s.named, trusted_right += s.right;
    worst = std::min(worst, share);
  }
  ASSERT_GT(scored, 0) << "no labelled marker file found";
  const double share = static_cast<double>(right) / named;
  std::printf(
      "label by geometry: %d files, %d of %d body markers right (%.1f %%), worst file %.0f %%, %d wrong "
      "with high confidence\n",
      scored, right, named, 100 * share, 100 * worst, sure_wrong);
  const double trusted_share = trusted_named ? static_cast<double>(trusted_right) / trusted_named : 1;
  std::printf("label by geometry: %d files trusted (>= %d agreed body markers): %d of %d right (%.1f %%)\n",
              trusted, kGeometricTrusted, trusted_right, trusted_named, 100 * trusted_share);
  // Pins of what was measured (80.7 % of all, 71 wrong markers agreed; 87.3 % of the 12 trusted files): the
  // guess is not reliable enough to be taken without the user's look, so the app always shows it as unsure.
  EXPECT_GE(share, 0.78);
  EXPECT_GE(trusted_share, 0.85);
}

}  // namespace
}  // namespace keypose
