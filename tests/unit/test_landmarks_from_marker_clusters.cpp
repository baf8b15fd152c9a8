// Numbered segment clusters (OptiTrack `Skeleton_LThigh1…`, gait-lab `PV1…`/`LTH1…`), unlabelled markers and
// hand-assigned ones, on small generated takes: the landmarks land where the clusters put them, sides come
// from the clusters' geometry whatever way the performer faces, and partial sets say what they lack.
#include "core/body/landmarks_from_marker_clusters.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "core/body/body_model.h"
#include "core/body/marker_set_aliases.h"
#include "core/body/prepare_body_motion.h"
#include "core/body/read_mapping_json.h"
#include "core/body/unlabelled_markers_message.h"
#include "support/test_data.h"

namespace keypose {
namespace {

using Vec = Eigen::Vector3d;

// Cluster markers around the segment points of a standing performer (x to the right, y forwards, z up).
// The pelvis cluster is a diamond (left, right, front, back), as OptiTrack's Hip1…4.
std::vector<std::pair<std::string, Vec>> optitrack_markers() {
  std::vector<std::pair<std::string, Vec>> m = {
      {"Hip1", {-0.13, 0, 1.0}},        {"Hip2", {0.13, 0, 1.0}},     {"Hip3", {0, 0.1, 1.0}},
      {"Hip4", {0, -0.1, 1.0}},         {"Chest1", {0, -0.12, 1.40}}, {"Chest2", {0.05, -0.12, 1.25}},
      {"Chest3", {-0.05, -0.12, 1.25}}, {"Head1", {0, 0.09, 1.68}},   {"Head2", {0, -0.09, 1.68}},
      {"Head3", {0.08, 0, 1.62}}};
  for (int side : {-1, 1}) {
    const std::string s = side < 0 ? "L" : "R";
    auto at = [&](double x, double y, double z) { return Vec(side * x, y, z); };
    m.push_back({s + "Shoulder1", at(0.19, 0.02, 1.46)});
    m.push_back({s + "Shoulder2", at(0.19, -0.02, 1.42)});
    m.push_back({s + "UArm1", at(0.22, 0, 1.30)});
    m.push_back({s + "UArm2", at(0.22, 0, 1.22)});
    m.push_back({s + "Hand1", at(0.24, 0.02, 0.84)});
    m.push_back({s + "Hand2", at(0.24, -0.02, 0.82)});
    m.push_back({s + "Thigh1", at(0.14, 0.04, 0.80)});
    m.push_back({s + "Thigh2", at(0.14, 0.04, 0.70)});
    m.push_back({s + "Shin1", at(0.12, 0.03, 0.34)});
    m.push_back({s + "Shin2", at(0.12, 0.03, 0.26)});
    m.push_back({s + "Foot1", at(0.11, 0.10, 0.05)});
    m.push_back({s + "Foot2", at(0.11, 0.04, 0.05)});
  }
  return m;
}

// Two frames: standing facing +y, then turned 90° (facing −x) and moved: sides must follow the body.
Take cluster_take(const std::vector<std::pair<std::string, Vec>>& markers, const std::string& prefix) {
  Take take;
  take.fps = 100;
  take.format = "c3d";
  take.source_unit = "mm";
  take.positions.resize(2, 3 * markers.size());
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 2, Vec::UnitZ()).toRotationMatrix();
  for (std::size_t i = 0; i < markers.size(); ++i) {
    take.labels.push_back(prefix + markers[i].first);
    take.positions.block<1, 3>(0, 3 * i) = markers[i].second.transpose().cast<float>();
    take.positions.block<1, 3>(1, 3 * i) =
        (turn * markers[i].second + Vec(2, 1, 0)).transpose().cast<float>();
  }
  take.valid = ValidityRX::Ones(2, markers.size());
  return take;
}

Vec landmark(const ClusterLandmarks& c, const std::string& name, int frame) {
  for (std::size_t i = 0; i < c.take.labels.size(); ++i)
    if (c.take.labels[i] == name)
      return c.take.positions.block<1, 3>(frame, 3 * i).transpose().cast<double>();
  ADD_FAILURE() << "no landmark " << name;
  return Vec::Zero();
}

TEST(LandmarksFromMarkerClusters, ReadsOptiTrackSkeletonClustersWithTheirSidesWhicheverWayTheBodyFaces) {
  auto c = landmarks_from_marker_clusters(cluster_take(optitrack_markers(), "Skeleton_"));
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->set, "OptiTrack Skeleton clusters");
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 2, Vec::UnitZ()).toRotationMatrix();
  for (int frame : {0, 1}) {
    // Back in the standing frame: left waist markers at −x, front ones at +y.
    auto local = [&](const char* n) {
      const Vec p = landmark(*c, n, frame);
      return frame == 0 ? p : Vec(turn.transpose() * (p - Vec(2, 1, 0)));
    };
    EXPECT_LT(local("LFWT").x(), local("RFWT").x()) << "frame " << frame;
    EXPECT_GT(local("LFWT").y(), local("LBWT").y()) << "frame " << frame;
    EXPECT_NEAR(local("LKNE").z(), 0.5 * (0.75 + 0.30), kFloatTakeM);          // midway thigh–shank
    EXPECT_NEAR(local("LANK").z(), 0.30 + 0.75 * (0.05 - 0.30), kFloatTakeM);  // 3/4 shank → foot
    EXPECT_NEAR(local("RELB").z(), 1.26 + 0.25 * (0.83 - 1.26), kFloatTakeM);  // 1/4 upper arm → hand
    EXPECT_NEAR(local("RSHO").x(), 0.19, kFloatTakeM);
    EXPECT_GT(local("CLAV").y(), local("C7").y());  // a back cluster still gives the chest marker in front
    EXPECT_GT(local("LFHD").z(), local("CLAV").z());
  }
}

TEST(LandmarksFromMarkerClusters, AFullClusterSetOpensUprightWithHeelsAndToesFromItsTwoMarkerFootClusters) {
  auto body = prepare_body_motion(cluster_take(optitrack_markers(), "Skeleton_"));
  ASSERT_TRUE(body.ok()) << body.error().message;
  EXPECT_EQ(body->mapping.rig, "OptiTrack Skeleton clusters");
  EXPECT_EQ(static_cast<int>(body->found.sum()), 33);  // heels, toes and MT5 from the foot clusters too
  EXPECT_TRUE(body->mapping.analyses_unavailable.empty());
  const int ltoe = body_model().index_of("LTOE"), lhee = body_model().index_of("LHEE");
  EXPECT_NE(body->mapping.sources[ltoe].find("foot cluster"), std::string::npos)
      << body->mapping.sources[ltoe];
  for (int f = 0; f < body->positions.rows();
       ++f)  // the toe ahead of the heel as the body faces (+y, then −x)
    EXPECT_GT((body->positions.block<1, 3>(f, 3 * ltoe) - body->positions.block<1, 3>(f, 3 * lhee))
                  .cast<double>()
                  .dot(f == 0 ? Eigen::RowVector3d(0, 1, 0) : Eigen::RowVector3d(-1, 0, 0)),
              0.1)
        << "frame " << f;
  EXPECT_NE(body->warnings[0].find("marker clusters"), std::string::npos);
  const int lknee = body_model().index_of("LKNE");
  EXPECT_NE(body->mapping.sources[lknee].find("thigh"), std::string::npos) << body->mapping.sources[lknee];
  EXPECT_GT(body->mapping.height_m, 1.0);
  EXPECT_LT(body->mapping.height_m, 2.2);
}

TEST(LandmarksFromMarkerClusters, ALowerBodyGaitClusterSetMapsItsLegsAndCannotBeNormalised) {
  std::vector<std::pair<std::string, Vec>> legs;
  for (const auto& [name, p] : optitrack_markers()) {
    std::string n = name;
    for (const auto& [from, to] :
         std::map<std::string, std::string>{{"Hip", "PV"}, {"Thigh", "TH"}, {"Shin", "SK"}, {"Foot", "FT"}})
      if (n.find(from) != std::string::npos) n.replace(n.find(from), from.size(), to);
    if (n != name) legs.push_back({n, p});
  }
  legs.back().first = "rft2";  // lower case, as Eb015's "pv4"
  auto body = prepare_body_motion(cluster_take(legs, ""));
  ASSERT_TRUE(body.ok()) << body.error().message;
  EXPECT_EQ(body->mapping.rig, "segment marker clusters");
  EXPECT_EQ(static_cast<int>(body->found.sum()), 15);  // 4 waist, LTHI, knees, ankles, heels, toes, MT5
  std::string unavailable;
  for (const auto& a : body->mapping.analyses_unavailable) unavailable += a + "; ";
  EXPECT_NE(unavailable.find("normalisation by the trunk"), std::string::npos) << unavailable;
  EXPECT_NE(unavailable.find("arm energy"), std::string::npos) << unavailable;
}

TEST(LandmarksFromMarkerClusters, AThreeMarkerFootClusterCarriesHeelAndToeAheadOfItWhicheverWayTheBodyFaces) {
  // A triangle on the shoe whose highest marker is at its front (as Eb015's RFT2): the heel-to-toe way comes
  // from under the shank, signed by the pelvis's front.
  std::vector<std::pair<std::string, Vec>> m = optitrack_markers();
  for (int side : {-1, 1}) {
    const std::string s = side < 0 ? "L" : "R";
    m.erase(
        std::remove_if(m.begin(), m.end(), [&](const auto& p) { return p.first.rfind(s + "Foot", 0) == 0; }),
        m.end());
    m.push_back({s + "Foot1", Vec(side * 0.13, 0.10, 0.04)});
    m.push_back({s + "Foot2", Vec(side * 0.11, 0.09, 0.09)});
    m.push_back({s + "Foot3", Vec(side * 0.10, 0.03, 0.04)});
  }
  auto c = landmarks_from_marker_clusters(cluster_take(m, "Skeleton_"));
  ASSERT_TRUE(c.ok()) << c.error().message;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 2, Vec::UnitZ()).toRotationMatrix();
  for (int frame : {0, 1}) {
    auto local = [&](const std::string& n) {
      const Vec p = landmark(*c, n, frame);
      return frame == 0 ? p : Vec(turn.transpose() * (p - Vec(2, 1, 0)));
    };
    for (const std::string s : {"L", "R"}) {
      EXPECT_GT(local(s + "TOE").y(), local(s + "HEE").y() + 0.15) << s << " frame " << frame;
      EXPECT_LT(local(s + "HEE").z(), 0.15) << s << " frame " << frame;
    }
  }
}

TEST(LandmarksFromMarkerClusters, RefusesLabelsThatAreNoClusterSetAndClustersWithoutAPelvis) {
  auto named = landmarks_from_marker_clusters(cluster_take({{"LKNE", {}}, {"RKNE", {}}, {"X1", {}}}, ""));
  ASSERT_FALSE(named.ok());
  EXPECT_EQ(named.error().code, ErrorCode::kUnsupportedFormat);
  auto no_pelvis = landmarks_from_marker_clusters(
      cluster_take({{"LTH1", {}}, {"LTH2", {}}, {"RTH1", {}}, {"RTH2", {}}, {"LSK1", {}}}, ""));
  ASSERT_FALSE(no_pelvis.ok());
  EXPECT_EQ(no_pelvis.error().code, ErrorCode::kNotEnoughData);
  EXPECT_NE(no_pelvis.error().message.find("pelvis"), std::string::npos);
}

TEST(UnlabelledMarkers, NamesAWordAndNumberSetAndTheWayToAssignIt) {
  const std::string m = unlabelled_markers_message({"Channel101", "Channel102", "Channel109", "Channel164"});
  EXPECT_NE(m.find("4 markers are unlabelled"), std::string::npos) << m;
  EXPECT_NE(m.find("Channel101 … Channel164"), std::string::npos) << m;
  EXPECT_NE(m.find("mapping dialog"), std::string::npos) << m;
  EXPECT_EQ(unlabelled_markers_message({"Channel1", "Channel2", "Marker3", "Channel4"}), "");
  EXPECT_EQ(unlabelled_markers_message({"LFWT", "RFWT", "LBWT", "RBWT"}), "");
}

TEST(UnlabelledMarkers, TooFewToLabelByPlaceAreRefusedWithThatMessageAndOpenOnceTheUserAssignsThem) {
  const BodyModel& model = body_model();
  std::vector<std::pair<std::string, Vec>> markers;
  for (std::size_t b = 0; b < model.markers.size(); ++b)
    markers.push_back({"Channel" + std::to_string(101 + b), model.markers[b].rest});
  Take take = cluster_take(markers, "");
  const Take few = cluster_take({markers.begin(), markers.begin() + 12}, "");  // too few to label by place
  auto refused = prepare_body_motion(few);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, ErrorCode::kNotEnoughData);
  EXPECT_NE(refused.error().message.find("unlabelled"), std::string::npos) << refused.error().message;
  for (std::size_t b = 0; b < model.markers.size(); ++b)
    take.mapping_override.parts.emplace_back(model.markers[b].name, "Channel" + std::to_string(101 + b));
  auto assigned = prepare_body_motion(take);
  ASSERT_TRUE(assigned.ok()) << assigned.error().message;
  EXPECT_EQ(static_cast<int>(assigned->found.sum()), kBodyMarkerCount);
  EXPECT_EQ(assigned->mapping.rig, "hand-assigned markers");
}

TEST(MarkerSetAliases, ReadsOptiTrackBiomechAndBaselineNames) {
  EXPECT_EQ(body_marker_alias(marker_base_name("Skeleton:LIAS")), "LFWT");
  EXPECT_EQ(body_marker_alias("RFAL"), "RANK");
  EXPECT_EQ(body_marker_alias("LPH"), "LBHD");
  EXPECT_EQ(body_marker_alias(marker_base_name("Skeleton_WaistRBack")), "RBWT");
  std::string set;
  body_marker_alias("LHLE", &set);
  EXPECT_EQ(set, "OptiTrack Biomech");
}

TEST(ReadMappingJson, AcceptsBodyMarkerNamesForHandAssignedMarkers) {
  const std::string text =
      R"({"format": "keypose-mapping", "parts": {"LFWT": "Channel101", "left hip": "j2"}})";
  auto m = read_mapping_json(ByteView(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->parts.size(), 2u);
  const std::string bad = R"({"parts": {"LFWX": "Channel101"}})";
  auto refused = read_mapping_json(ByteView(reinterpret_cast<const std::uint8_t*>(bad.data()), bad.size()));
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("LFWX"), std::string::npos);
}

}  // namespace
}  // namespace keypose
