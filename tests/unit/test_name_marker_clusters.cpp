// Unlabelled markers in rigid segment clusters (as active-marker systems place them): on a generated dancer
// whose markers carry only channel numbers, in a file with X up, turning as she dances, the clusters are
// found, named by their places on the body with the right sides, and the take opens with the 33 markers.
#include "core/body/name_marker_clusters.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "core/body/group_rigid_clusters.h"
#include "core/body/prepare_body_motion.h"

namespace keypose {
namespace {

using Vec = Eigen::Vector3d;
using Pose = Eigen::Isometry3d;

// A segment: its markers at rest (x right, y forwards, z up), the joint it turns about and its parent.
struct Segment {
  std::string name;  // the name name_marker_clusters should give (without the number)
  int parent;        // -1: the pelvis, carried by the whole body's motion
  Vec joint;
  std::vector<Vec> markers;
};

std::vector<Segment> dancer() {
  // Not at the Plug-in Gait places (the geometric labeller would take those): a sacral plate, a crown of four
  // on a headband, pairs on the chest and the back, as active-marker systems place them.
  std::vector<Segment> s = {
      {"PELVIS",
       -1,
       {0, 0, 0.95},
       {{-0.05, -0.14, 0.98}, {0.05, -0.14, 0.98}, {-0.05, -0.15, 1.06}, {0.05, -0.15, 1.06}}},
      {"THORAX",
       0,
       {0, 0, 1.05},
       {{0.05, 0.12, 1.26}, {0.05, 0.11, 1.38}, {-0.04, -0.13, 1.32}, {-0.04, -0.12, 1.46}}},
      {"HEAD", 1, {0, 0, 1.5}, {{0, 0.09, 1.70}, {0.09, 0, 1.71}, {0, -0.09, 1.70}, {-0.09, 0, 1.72}}}};
  for (int side : {-1, 1}) {
    const std::string l = side < 0 ? "L" : "R";
    auto at = [&](double x, double y, double z) { return Vec(side * x, y, z); };
    const int thorax = 1, pelvis = 0;
    s.push_back({l + "UARM",
                 thorax,
                 at(0.19, 0, 1.44),
                 {at(0.24, 0.03, 1.32), at(0.25, -0.03, 1.28), at(0.23, 0.02, 1.22)}});
    s.push_back({l + "HAND",
                 static_cast<int>(s.size()) - 1,
                 at(0.23, 0, 1.14),
                 {at(0.22, 0.03, 0.88), at(0.26, -0.02, 0.88), at(0.24, 0.02, 0.80)}});
    // Thigh clusters on the side of the thigh (a lateral wand), as gait labs and PhoeniX place them.
    s.push_back({l + "THIGH",
                 pelvis,
                 at(0.09, 0, 0.92),
                 {at(0.17, 0.02, 0.72), at(0.18, -0.02, 0.64), at(0.17, 0.01, 0.58)}});
    s.push_back({l + "FOOT",
                 static_cast<int>(s.size()) - 1,
                 at(0.11, 0, 0.52),
                 {at(0.11, -0.02, 0.08), at(0.10, -0.08, 0.04), at(0.11, 0.15, 0.03), at(0.16, 0.09, 0.03)}});
  }
  return s;
}

// Each segment's turn about its joint at time t (s): arms swing and bend, legs step in turn, the trunk
// twists.
bool ends_with(const std::string& name, const std::string& end) {
  return name.size() >= end.size() && name.compare(name.size() - end.size(), end.size(), end) == 0;
}

Eigen::Matrix3d local_turn(const std::string& name, double t) {
  const double pi = std::acos(-1.0), w = 2 * pi * 0.5;
  const double sign = name[0] == 'L' ? 1 : -1;
  auto about = [](double angle, const Vec& axis) {
    return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  };
  if (name == "THORAX")
    return about(0.35 * std::sin(w * t), Vec::UnitZ()) * about(0.15 * std::sin(0.5 * w * t), Vec::UnitX());
  if (name == "HEAD") return about(0.25 * std::sin(1.5 * w * t), Vec::UnitX());
  if (ends_with(name, "UARM"))
    return about(0.8 * std::sin(w * t + sign), Vec::UnitX()) *
           about(sign * 0.4 * (1 + std::sin(0.7 * w * t)), Vec::UnitY());
  if (ends_with(name, "HAND")) return about(0.6 + 0.5 * std::sin(1.3 * w * t), Vec::UnitX());
  if (ends_with(name, "THIGH")) return about(0.3 * std::sin(w * t + (sign > 0 ? 0 : pi)), Vec::UnitX());
  if (ends_with(name, "FOOT"))
    return about(-0.5 * (1 - std::cos(w * t + (sign > 0 ? 0 : pi))) / 2, Vec::UnitX());
  return Eigen::Matrix3d::Identity();
}

struct Generated {
  Take take;
  std::vector<std::string> truth;  // per marker: the segment name it is on
};

// 10 s at 60 fps, markers shuffled and named Channel1…, 1 mm noise, the file's up is X.
Generated generated_dancer() {
  const std::vector<Segment> segments = dancer();
  std::vector<std::pair<int, int>> markers;  // segment, marker
  for (int s = 0; s < static_cast<int>(segments.size()); ++s)
    for (int k = 0; k < static_cast<int>(segments[s].markers.size()); ++k) markers.emplace_back(s, k);
  std::mt19937 random(7);
  std::shuffle(markers.begin(), markers.end(), random);
  std::normal_distribution<double> noise(0, 0.001);
  const int frames = 600, n = static_cast<int>(markers.size());
  Generated g;
  g.take.fps = 60;
  g.take.format = "c3d";
  g.take.positions.resize(frames, 3 * n);
  g.take.valid = ValidityRX::Ones(frames, n);
  for (int i = 0; i < n; ++i) {
    g.take.labels.push_back("Channel" + std::to_string(101 + i));
    g.truth.push_back(segments[markers[i].first].name);
  }
  // The file's axes: its X is up (a proper turn: x→y, y→z, z→x).
  Eigen::Matrix3d to_file;
  to_file << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  for (int f = 0; f < frames; ++f) {
    const double t = f / 60.0;
    std::vector<Pose> pose(segments.size());
    for (std::size_t s = 0; s < segments.size(); ++s) {
      const Segment& seg = segments[s];
      const Pose parent =
          seg.parent < 0
              ? Pose(Eigen::Translation3d(0.4 * std::sin(0.3 * t), 0.5 * t, 0.03 * std::sin(4 * t)) *
                     Eigen::AngleAxisd(0.6 * t, Vec::UnitZ()))
              : pose[seg.parent];
      pose[s] = parent * Eigen::Translation3d(seg.joint) * Pose(local_turn(seg.name, t)) *
                Eigen::Translation3d(-seg.joint);
    }
    for (int i = 0; i < n; ++i) {
      const auto [s, k] = markers[i];
      const Vec p = pose[s] * segments[s].markers[k] + Vec(noise(random), noise(random), noise(random));
      g.take.positions.block<1, 3>(f, 3 * i) = (to_file * p).transpose().cast<float>();
    }
  }
  return g;
}

TEST(GroupRigidClusters, FindsEachSegmentsMarkersOfAGeneratedDancer) {
  const Generated g = generated_dancer();
  const auto clusters = group_rigid_clusters(g.take);
  ASSERT_EQ(clusters.size(), 11u);
  for (const auto& c : clusters)
    for (int m : c) EXPECT_EQ(g.truth[m], g.truth[c.front()]) << g.take.labels[m];
}

TEST(GroupRigidClusters, KeepsMarkersApartThatMoveApartOrAreFarApart) {
  Take take;
  take.fps = 60;
  const int frames = 200;
  take.positions.resize(frames, 9);
  take.valid = ValidityRX::Ones(frames, 3);
  take.labels = {"a", "b", "c"};
  for (int f = 0; f < frames; ++f) {
    const float x = 0.01f * static_cast<float>(f);
    take.positions.row(f) << x, 0, 1, x + 0.1f, 0, 1,            // a and b rigid, 10 cm apart
        x, 0.2f * std::sin(0.1f * static_cast<float>(f)), 1.1f;  // c moves against them
  }
  const auto clusters = group_rigid_clusters(take);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_EQ(clusters[0], (std::vector<int>{0, 1}));
  RigidClusterOptions narrow;
  narrow.max_span_m = 0.05;
  EXPECT_EQ(group_rigid_clusters(take, narrow).size(), 3u);
}

TEST(NameMarkerClusters, NamesEveryClusterOfAGeneratedDancerWithItsSide) {
  const Generated g = generated_dancer();
  auto named = name_marker_clusters(g.take, group_rigid_clusters(g.take));
  ASSERT_TRUE(named) << named.error().message;
  EXPECT_EQ(named->segments, 11);
  EXPECT_EQ(named->unused, 0);
  for (int m = 0; m < g.take.marker_count(); ++m) {
    std::string label = named->take.labels[m];
    while (!label.empty() && std::isdigit(static_cast<unsigned char>(label.back()))) label.pop_back();
    EXPECT_EQ(label, g.truth[m]) << g.take.labels[m];
  }
}

TEST(NameMarkerClusters, OpensTheGeneratedDancerWithThe33MarkersUprightAndUnmirrored) {
  const Generated g = generated_dancer();
  auto motion = prepare_body_motion(g.take);
  ASSERT_TRUE(motion) << motion.error().message;
  EXPECT_EQ(motion->found.sum(), 33);
  EXPECT_EQ(motion->mapping.rig, "unlabelled marker clusters (a guess)");
  for (double c : motion->mapping.confidence) EXPECT_LT(c, 0.8);  // a guess: the mapping dialog opens
  // Upright, and the left side on the left: (right − left) × (toe − heel) points up in every frame.
  auto at = [&](int f, const char* name) {
    const int b = std::find_if(motion->mapping.parts.begin(), motion->mapping.parts.end(),
                               [&](const std::string& p) { return p == name; }) -
                  motion->mapping.parts.begin();
    return Vec(motion->positions.block<1, 3>(f, 3 * b).transpose().cast<double>());
  };
  int upright = 0, unmirrored = 0;
  for (int f = 0; f < motion->positions.rows(); ++f) {
    upright += at(f, "LFHD").z() > at(f, "LANK").z() + 1.0;
    unmirrored += (at(f, "RFWT") - at(f, "LFWT")).cross(at(f, "LTOE") - at(f, "LHEE")).z() > 0;
  }
  EXPECT_EQ(upright, motion->positions.rows());
  EXPECT_EQ(unmirrored, motion->positions.rows());
}

TEST(NameMarkerClusters, SaysWhatTheLayoutLacks) {
  Generated g = generated_dancer();
  // Without the head's markers (the four highest clusters' markers renamed away is not enough: drop them).
  std::vector<std::vector<int>> clusters = group_rigid_clusters(g.take);
  clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                [&](const std::vector<int>& c) {
                                  return g.truth[c.front()] != "HEAD" &&
                                         g.truth[c.front()].find("FOOT") == std::string::npos &&
                                         g.truth[c.front()] != "PELVIS";
                                }),
                 clusters.end());
  auto named = name_marker_clusters(g.take, clusters);
  ASSERT_FALSE(named);
  EXPECT_NE(named.error().message.find("too few"), std::string::npos) << named.error().message;
}

}  // namespace
}  // namespace keypose
