#include "core/body/map_markers_to_body.h"

#include <gtest/gtest.h>

#include "core/body/body_model.h"
#include "support/test_data.h"

namespace keypose {
namespace {

Take rest_take(const std::vector<std::string>& drop, const std::string& prefix) {
  const BodyModel& model = body_model();
  Take take;
  take.fps = 100;
  std::vector<Eigen::Vector3d> points;
  for (const auto& m : model.markers) {
    if (std::find(drop.begin(), drop.end(), m.name) != drop.end()) continue;
    take.labels.push_back(prefix + m.name);
    points.push_back(m.rest);
  }
  take.labels.push_back(prefix + "RTHI");  // an extra marker of the 41-marker set: ignored
  points.push_back(Eigen::Vector3d(0.16, 0.03, 0.7));
  take.positions.resize(2, 3 * points.size());
  for (size_t i = 0; i < points.size(); ++i)
    for (int t = 0; t < 2; ++t) take.positions.block<1, 3>(t, 3 * i) = points[i].transpose().cast<float>();
  take.valid = ValidityRX::Ones(2, points.size());
  return take;
}

TEST(MapMarkersToBody, FindsNamesBehindASubjectPrefixCaseInsensitively) {
  EXPECT_EQ(body_marker_for_label("Dancer 1:LFHD"), 0);
  EXPECT_EQ(body_marker_for_label("rfhd"), 1);
  EXPECT_EQ(body_marker_for_label(" LMT5 "), 32);
  EXPECT_EQ(body_marker_for_label("RTHI"), -1);
  EXPECT_EQ(count_body_markers({"a:LFHD", "a:LFHD", "b:RFHD", "x"}), 2);
}

TEST(MapMarkersToBody, CopiesPresentMarkersAndSynthesisesMissingOnesFromTheRestPose) {
  const Take take = rest_take({"RFIN", "LTOE"}, "sub:");
  auto mapped = map_markers_to_body(take);
  ASSERT_TRUE(mapped.ok()) << mapped.error().message;
  const BodyMotion& m = mapped->motion;
  const BodyModel& model = body_model();
  EXPECT_EQ(m.found.sum(), 31);
  EXPECT_EQ(m.synthesized(0, model.index_of("RFIN")), 1);
  // The rest pose is the reference, so a synthesised marker lands where the rest pose has it.
  for (int b = 0; b < kBodyMarkerCount; ++b)
    EXPECT_LT((m.positions.block<1, 3>(1, 3 * b).transpose().cast<double>() - model.markers[b].rest).norm(),
              kFloatTakeM)
        << model.markers[b].name;
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("RFIN"), std::string::npos);
}

TEST(MapMarkersToBody, RefusesATakeWithoutTheWaistMarkers) {
  const Take take = rest_take({"LFWT", "RBWT"}, "");
  auto mapped = map_markers_to_body(take);
  ASSERT_FALSE(mapped.ok());
  EXPECT_EQ(mapped.error().code, ErrorCode::kNotEnoughData);
  EXPECT_NE(mapped.error().message.find("LFWT, RBWT"), std::string::npos) << mapped.error().message;
}

}  // namespace
}  // namespace keypose
