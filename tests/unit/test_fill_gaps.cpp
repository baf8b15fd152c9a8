#include "core/signal/fill_gaps.h"

#include <gtest/gtest.h>

#include "support/test_data.h"

namespace keypose {
namespace {

TEST(FillGaps, InterpolatesLinearlyInsideAndHoldsAtTheEnds) {
  MatrixRXf p(6, 3);
  for (int t = 0; t < 6; ++t) p.row(t) << t, 2.0f * t, -t;
  ValidityRX valid(6, 1);
  valid << 0, 1, 0, 0, 1, 0;
  p.row(0).setConstant(99);  // invalid samples hold garbage
  p.row(2).setConstant(99);
  p.row(3).setConstant(99);
  p.row(5).setConstant(99);
  const FilledPositions f = fill_gaps(p, valid);
  MatrixRXf expected(6, 3);
  expected << 1, 2, -1, 1, 2, -1, 2, 4, -2, 3, 6, -3, 4, 8, -4, 4, 8, -4;
  EXPECT_EIGEN_NEAR(f.positions, expected, 1e-12);
  EXPECT_NEAR(f.filled_share, 4.0 / 6.0, 1e-12);
  EXPECT_TRUE(f.never_valid.empty());
}

TEST(FillGaps, MarkerNeverSeenIsReportedAndLeftAlone) {
  MatrixRXf p = MatrixRXf::Constant(3, 6, 5.0f);
  ValidityRX valid(3, 2);
  valid << 1, 0, 1, 0, 1, 0;
  const FilledPositions f = fill_gaps(p, valid);
  ASSERT_EQ(f.never_valid.size(), 1u);
  EXPECT_EQ(f.never_valid[0], 1);
  EXPECT_EIGEN_NEAR(f.positions, p, 0.0);
}

}  // namespace
}  // namespace keypose
