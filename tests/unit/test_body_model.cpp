#include "core/body/body_model.h"

#include <set>

#include <gtest/gtest.h>

namespace keypose {
namespace {

TEST(BodyModel, HasTheMethodsThirtyThreeMarkersInOrder) {
  const std::vector<std::string> expected = {
      "LFHD", "RFHD", "LBHD", "RBHD", "C7",   "T10",  "CLAV", "STRN", "RSHO", "LSHO", "RELB",
      "RWRA", "RWRB", "RFIN", "LELB", "LWRA", "LWRB", "LFIN", "LFWT", "RFWT", "LBWT", "RBWT",
      "RKNE", "RANK", "RHEE", "RTOE", "RMT5", "LTHI", "LKNE", "LANK", "LHEE", "LTOE", "LMT5"};
  const BodyModel& model = body_model();
  ASSERT_EQ(model.markers.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(model.markers[i].name, expected[i]);
}

TEST(BodyModel, EveryLinkJoinsExistingMarkersAndLevelsGrowByOne) {
  const BodyModel& model = body_model();
  for (const auto& m : model.markers) {
    if (m.parent == kBodyCenter) {
      EXPECT_EQ(m.level, 1) << m.name;
    } else {
      ASSERT_GE(m.parent, 0) << m.name;
      ASSERT_LT(m.parent, kBodyMarkerCount) << m.name;
      EXPECT_EQ(m.level, model.markers[m.parent].level + 1) << m.name;
    }
    EXPECT_GT(m.limb_length, 0.01) << m.name;
    EXPECT_LT(m.limb_length, 0.6) << m.name;
  }
  // The waist markers are level one: the method's "positions directly connected to the body centre".
  for (const char* name : {"LFWT", "RFWT", "LBWT", "RBWT"})
    EXPECT_EQ(model.markers[model.index_of(name)].level, 1);
}

TEST(BodyModel, MassWeightsAddUpToTheBodysMassDistribution) {
  const BodyModel& model = body_model();
  std::vector<double> per_element(model.elements.size(), 0.0);
  double total = 0;
  for (const auto& m : model.markers) {
    if (m.element >= 0) per_element[m.element] += m.mass_weight;
    total += m.mass_weight;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  for (size_t e = 0; e < model.elements.size(); ++e)
    EXPECT_NEAR(per_element[e], model.elements[e].mass_fraction, 1e-12) << model.elements[e].name;
}

TEST(BodyModel, MassWeightsMatchTable22AsRead) {
  const BodyModel& model = body_model();
  auto w = [&](const char* n) { return model.markers[model.index_of(n)].mass_weight; };
  EXPECT_NEAR(w("LFHD"), 0.0175, 1e-12);
  EXPECT_NEAR(w("STRN"), 0.043, 1e-12);
  EXPECT_NEAR(w("LBWT"), 0.043, 1e-12);
  EXPECT_NEAR(w("RELB"), 0.036, 1e-12);
  EXPECT_NEAR(w("RWRA"), 0.011, 1e-12);
  EXPECT_NEAR(w("RKNE"), 0.114, 1e-12);
  EXPECT_NEAR(w("LKNE"), 0.114, 1e-12);
  EXPECT_NEAR(w("RANK"), 0.053, 1e-12);
  EXPECT_EQ(w("LTHI"), 0.0);
  // The two printing errors of Table 2.2, read as the mass distribution implies.
  EXPECT_NEAR(w("RFIN"), 0.007, 1e-12);
  EXPECT_NEAR(w("RTOE"), 0.006, 1e-12);
}

TEST(BodyModel, EndEffectorsAreHandsAndFeet) {
  const BodyModel& model = body_model();
  std::set<std::string> names;
  for (const auto& e : model.end_effectors) {
    names.insert(e.name);
    EXPECT_FALSE(e.markers.empty());
  }
  EXPECT_EQ(names, (std::set<std::string>{"left_hand", "right_hand", "left_foot", "right_foot"}));
}

TEST(BodyModel, RestPoseIsRightHandedZUpFacingY) {
  const BodyModel& model = body_model();
  auto rest = [&](const char* n) { return model.markers[model.index_of(n)].rest; };
  EXPECT_GT(rest("RSHO").x(), 0);                 // X is the performer's right
  EXPECT_GT(rest("STRN").y(), rest("T10").y());   // Y is the front
  EXPECT_GT(rest("LFHD").z(), rest("LFWT").z());  // Z is up
}

}  // namespace
}  // namespace keypose
