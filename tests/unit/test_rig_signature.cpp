#include "core/body/rig_signature.h"

#include <gtest/gtest.h>

namespace keypose {
namespace {

// The values web/src/io/mapping-store.js rigSignature gives for the same labels (node, December 2026), so a
// fix exported from the app applies to the same rigs in `keypose index build --mapping`.
TEST(RigSignature, MatchesTheAppsSignature) {
  EXPECT_EQ(rig_signature({"LFWT", "RFWT", "Hips", "mixamorig:LeftArm"}), "4-1a0f591b");
  EXPECT_EQ(rig_signature({"腰", "a"}), "2-1a1cc406");
}

TEST(RigSignature, DoesNotDependOnTheLabelsOrderButOnEveryLabel) {
  EXPECT_EQ(rig_signature({"b", "a", "c"}), rig_signature({"c", "b", "a"}));
  EXPECT_NE(rig_signature({"a", "b", "c"}), rig_signature({"a", "b", "d"}));
}

}  // namespace
}  // namespace keypose
