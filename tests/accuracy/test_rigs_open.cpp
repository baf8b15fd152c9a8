// Every humanoid file of ../shared/data/rigs (the conventions found in the wild) and every motion file of
// ../shared/data opens as a dancer: mapped onto the 33-marker body model, upright (head above the feet) and
// of human height. Prints one line per file (rig, markers, height) and the counts.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/body_model.h"
#include "core/body/fit_upright_and_scale.h"
#include "core/body/map_humanoid_joints.h"
#include "core/body/map_joints_to_body.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/read_take.h"
#include "support/test_data.h"

namespace keypose {
namespace {

namespace fs = std::filesystem;

struct Opened {
  bool ok = false;
  std::string message;
  BodyMotion motion;
};

std::string lower_extension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

Opened open(const fs::path& path) {
  Opened o;
  std::vector<std::uint8_t> companion;
  if (lower_extension(path) == ".amc") {
    const std::string stem = path.stem().string();
    const fs::path asf = path.parent_path() / (stem.substr(0, stem.find('_')) + ".asf");
    if (!fs::exists(asf)) {
      o.message = "no ASF beside it";
      return o;
    }
    companion = testing::read_bytes(asf.string());
  }
  const auto bytes = testing::read_bytes(path.string());
  auto take = read_take(bytes, path.filename().string(), companion);
  if (!take) {
    o.message = take.error().message;
    return o;
  }
  auto body = prepare_body_motion(*take);
  if (!body) {
    o.message = body.error().message;
    return o;
  }
  o.ok = true;
  o.motion = std::move(*body);
  return o;
}

// Head above the feet in most frames: the forehead markers' mean over the ankle markers' mean.
double upright_share(const BodyMotion& m) {
  const BodyModel& model = body_model();
  const int lf = model.index_of("LFHD"), rf = model.index_of("RFHD"), la = model.index_of("LANK"),
            ra = model.index_of("RANK");
  int up = 0;
  for (Eigen::Index t = 0; t < m.positions.rows(); ++t)
    up += m.positions(t, 3 * lf + 2) + m.positions(t, 3 * rf + 2) >
          m.positions(t, 3 * la + 2) + m.positions(t, 3 * ra + 2);
  return m.positions.rows() ? static_cast<double>(up) / m.positions.rows() : 0;
}

TEST(RigsOpen, EveryRigFileOpensUprightAndOfHumanHeightPin) {
  KEYPOSE_REQUIRE_FILE(source, "rigs/SOURCE.txt");
  const fs::path dir = fs::path(source).parent_path();
  int files = 0, opened = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string ext = lower_extension(entry.path());
    if (ext != ".bvh" && ext != ".c3d") continue;  // FBX and GLB are read by the app (e2e/rigs.spec.js)
    ++files;
    const Opened o = open(entry.path());
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(o.ok) << name << ": " << o.message;
    if (!o.ok) continue;
    ++opened;
    const BodyMapping& m = o.motion.mapping;
    const int found = static_cast<int>(o.motion.found.sum());
    std::printf("%-45s %-32s %2d/33 found  %.2f m  upright %.0f %%%s\n", name.c_str(), m.rig.c_str(), found,
                m.height_m, 100 * upright_share(o.motion),
                m.analyses_unavailable.empty() ? "" : "  (partial set)");
    EXPECT_GT(upright_share(o.motion), 0.9) << name;
    EXPECT_GE(m.height_m, 1.0) << name;
    EXPECT_LE(m.height_m, 2.2) << name;
    if (m.analyses_unavailable.empty() && o.motion.mapping.parts.size() == kBodyMarkerCount)
      EXPECT_GE(found, 30) << name << ": a full marker set";
  }
  std::printf("rigs: %d of %d BVH/C3D files open as a dancer\n", opened, files);
  EXPECT_EQ(files, 8);
  EXPECT_EQ(opened, files);
}

// Every motion file opens with at least 30 of the 33 markers or as a stated partial mapping (what it lacks in
// analyses_unavailable), upright and 1.0-2.2 m tall; unlabelled markers too (PhoeniX Channel101…, labelled
// as segment clusters). A refusal would have to say the markers are unlabelled and how to assign them.
TEST(RigsOpen, EveryMotionFileOfTheDataOpensWithThirtyMarkersOrAStatedPartialMappingPin) {
  const std::string dir = testing::data_dir();
  if (dir.empty()) {
    if (testing::data_required()) FAIL() << "missing test data";
    GTEST_SKIP() << "test data absent (set KEYPOSE_DATA)";
  }
  int files = 0, opened = 0, partial = 0, unlabelled = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = lower_extension(entry.path());
    const std::string name = entry.path().filename().string();
    const bool motion = ext == ".bvh" || ext == ".c3d" || ext == ".trc" || ext == ".amc" ||
                        (ext == ".json" && name == "skeletons.json");
    if (!motion) continue;
    ++files;
    const Opened o = open(entry.path());
    const std::string rel = fs::relative(entry.path(), dir).string();
    if (!o.ok) {
      std::printf("REFUSED %-60s %s\n", rel.c_str(), o.message.c_str());
      const bool says_unlabelled = o.message.find("unlabelled") != std::string::npos;
      unlabelled += says_unlabelled;
      EXPECT_TRUE(says_unlabelled) << rel << ": refused for another reason: " << o.message;
      continue;
    }
    ++opened;
    const BodyMapping& m = o.motion.mapping;
    const int found = static_cast<int>(o.motion.found.sum());
    const bool stated_partial = !m.analyses_unavailable.empty() && !m.missing.empty();
    partial += found < 30;
    std::printf("%-60s %-32s %2d/33  %.2f m  upright %3.0f %%%s\n", rel.c_str(), m.rig.c_str(), found,
                m.height_m, 100 * upright_share(o.motion), stated_partial ? "  (partial)" : "");
    EXPECT_TRUE(found >= 30 || stated_partial) << rel << ": " << found << "/33 and no partial mapping stated";
    EXPECT_GT(upright_share(o.motion), 0.9) << rel;
    EXPECT_GE(m.height_m, 1.0) << rel;
    EXPECT_LE(m.height_m, 2.2) << rel;
  }
  std::printf(
      "data: %d of %d motion files open as a dancer (%d of them partial marker sets); %d refused as "
      "unlabelled\n",
      opened, files, partial, unlabelled);
  EXPECT_GT(files, 0);
  EXPECT_EQ(opened, files);
}

// The CMU salsa couple (cmu-amc 60 lead, 61 follow, one take) and the modern dancer (05) from their ASF
// skeletons: human heights from the proportions (ASF `:units length 0.45`, 1/0.45 inch a unit). Their bones
// say the same by the usual ratios (femur and tibia about 0.245 of the height): 60 about 1.68 m, 61 about
// 1.53 m. Pinned as measured: 1.64, 1.50 and 1.65 m. The 1.31 m reported for "the CMU salsa" (issue 26) is
// another file: rigs/bvh_daz_cmu_60_10_salsa.bvh, subject 60's take 10 retargeted onto a DAZ figure and
// scaled by its publisher to a 1.3 m figure in metres (thigh 0.29 m, shin 0.35 m; forehead 1.20 m above the
// floor at the 90th percentile), pinned here as the file gives it.
TEST(RigsOpen, CmuSalsaCoupleAndModernDancerStandAtHumanHeightTheDazSalsaBvhAtItsFiguresPin) {
  KEYPOSE_REQUIRE_FILE(lead, "cmu-amc/60_12.amc");
  KEYPOSE_REQUIRE_FILE(follow, "cmu-amc/61_12.amc");
  KEYPOSE_REQUIRE_FILE(modern, "cmu-amc/05_02.amc");
  KEYPOSE_REQUIRE_FILE(daz, "rigs/bvh_daz_cmu_60_10_salsa.bvh");
  struct Pin {
    std::string path;
    double height_m;
    bool human;  // from the subject's own skeleton
  };
  const Pin pins[] = {{lead, 1.64, true}, {follow, 1.50, true}, {modern, 1.65, true}, {daz, 1.31, false}};
  for (const Pin& pin : pins) {
    const Opened o = open(pin.path);
    ASSERT_TRUE(o.ok) << pin.path << ": " << o.message;
    const BodyMapping& m = o.motion.mapping;
    std::printf("%-32s %-30s %.3f m tall (scale %.3f: %s)\n", fs::path(pin.path).filename().string().c_str(),
                m.rig.c_str(), m.height_m, m.scale, m.scale_basis.c_str());
    if (pin.human) {
      EXPECT_GE(m.height_m, 1.45) << pin.path;
      EXPECT_LE(m.height_m, 1.95) << pin.path;
    }
    EXPECT_NEAR(m.height_m, pin.height_m, 0.01) << pin.path;
  }
}

// The mapper's cost (recognising the rig, standing it upright at human size) against reading the file, on the
// Mixamo BVH repeated to three minutes.
TEST(RigsOpen, TheMapperAddsAtMostFivePercentToReadingAThreeMinuteTakePin) {
  KEYPOSE_REQUIRE_FILE(path, "rigs/bvh_mixamo_gangnam_style.bvh");
  const auto bytes = testing::read_bytes(path);
  std::string text(bytes.begin(), bytes.end());
  const std::size_t motion = text.find("Frame Time:");
  const std::size_t first_frame = text.find('\n', motion) + 1;
  const std::string frames = text.substr(first_frame);
  const int per_copy = static_cast<int>(std::count(frames.begin(), frames.end(), '\n'));
  const int copies = (180 * 60 + per_copy - 1) / per_copy;
  std::string longer = text.substr(0, text.find("Frames:")) + "Frames: " + std::to_string(copies * per_copy) +
                       "\n" + text.substr(motion, first_frame - motion);
  for (int c = 0; c < copies; ++c) longer += frames;
  const ByteView view(reinterpret_cast<const std::uint8_t*>(longer.data()), longer.size());
  using Clock = std::chrono::steady_clock;
  double read_s = 1e9, map_s = 1e9;
  for (int repeat = 0; repeat < 3; ++repeat) {  // the best of three: the machine is shared
    const auto t0 = Clock::now();
    auto take = read_take(view, "long.bvh");
    const auto t1 = Clock::now();
    ASSERT_TRUE(take.ok()) << take.error().message;
    const JointMapping m =
        map_humanoid_joints(take->labels, take->parents, take->positions.topRows(1).cast<double>());
    auto joints = map_joints_to_body(*take);
    ASSERT_TRUE(joints.ok());
    const auto t2 = Clock::now();
    fit_upright_and_scale(*joints, take->source_unit, false);
    const auto t3 = Clock::now();
    // The mapper: recognition (once, and again inside map_joints_to_body) and the upright/size fit; the
    // marker placement per frame is the old cost, timed apart.
    const auto r0 = Clock::now();
    const JointMapping again =
        map_humanoid_joints(take->labels, take->parents, take->positions.topRows(1).cast<double>());
    const auto r1 = Clock::now();
    EXPECT_EQ(again.column, m.column);
    read_s = std::min(read_s, std::chrono::duration<double>(t1 - t0).count());
    map_s = std::min(map_s, std::chrono::duration<double>((r1 - r0) + (t3 - t2)).count());
    (void)t2;
  }
  std::printf(
      "3-minute take (%d frames): reading %.1f ms, mapper (recognise + upright/size) %.2f ms = %.2f %%\n",
      copies * per_copy, 1e3 * read_s, 1e3 * map_s, 100 * map_s / read_s);
  EXPECT_LE(map_s, 0.05 * read_s);
}

}  // namespace
}  // namespace keypose
