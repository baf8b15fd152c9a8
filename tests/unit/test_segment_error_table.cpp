#include "core/keypose/segment_error_table.h"

#include <cstdlib>

#include <gtest/gtest.h>

namespace keypose {
namespace {

// The error summed frame by frame, as the table's definition says.
double direct(const MatrixRX& p, int a, int b) {
  double e = 0;
  for (int t = a; t <= b; ++t) {
    const double u = static_cast<double>(t - a) / (b - a);
    e += (p.row(t) - ((1 - u) * p.row(a) + u * p.row(b))).squaredNorm();
  }
  return e;
}

TEST(SegmentErrorTable, EqualsTheErrorSummedFrameByFrame) {
  std::srand(3);
  MatrixRX p = MatrixRX::Random(400, 12) + MatrixRX::Constant(400, 12, 2.5);  // off the origin, like a take
  const SegmentErrorTable table(p);
  for (auto [a, b] : {std::pair{0, 1}, {0, 399}, {17, 18}, {17, 250}, {120, 121}, {398, 399}, {5, 9}})
    EXPECT_NEAR(table.squared_error(a, b), direct(p, a, b), 1e-8 * (1 + direct(p, a, b))) << a << ".." << b;
}

TEST(SegmentErrorTable, StraightLineMotionHasNoError) {
  MatrixRX p(50, 3);
  for (int t = 0; t < 50; ++t) p.row(t) << 0.02 * t, -0.01 * t + 1, 3;
  const SegmentErrorTable table(p);
  EXPECT_NEAR(table.squared_error(0, 49), 0, 1e-12);
  EXPECT_NEAR(table.squared_error(10, 30), 0, 1e-12);
  EXPECT_EQ(table.squared_error(30, 10), 0);  // not a stretch
}

TEST(SegmentErrorTable, ConsecutiveStretchesAddUp) {
  std::srand(5);
  const MatrixRX p = MatrixRX::Random(60, 6);
  const SegmentErrorTable table(p);
  // Frame 20 is rebuilt exactly by both stretches, so it adds nothing twice.
  EXPECT_NEAR(table.squared_error(0, 20) + table.squared_error(20, 59), direct(p, 0, 20) + direct(p, 20, 59),
              1e-9);
}

}  // namespace
}  // namespace keypose
