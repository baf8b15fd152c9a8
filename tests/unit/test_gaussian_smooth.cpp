#include "core/signal/gaussian_smooth.h"

#include <cmath>

#include <gtest/gtest.h>

#include "support/test_data.h"

namespace keypose {
namespace {

TEST(GaussianSmooth, KeepsConstantsAndRamps) {
  MatrixRX c = MatrixRX::Constant(50, 2, 3.5);
  EXPECT_EIGEN_NEAR(gaussian_smooth(c, 2.0), c, 1e-12);
  MatrixRX ramp(50, 1);
  for (int t = 0; t < 50; ++t) ramp(t, 0) = 0.1 * t;
  // A symmetric kernel keeps a ramp unchanged away from the ends.
  const MatrixRX s = gaussian_smooth(ramp, 2.0);
  EXPECT_EIGEN_NEAR(s.middleRows(10, 30), ramp.middleRows(10, 30), 1e-12);
}

TEST(GaussianSmooth, AttenuatesNoiseAboveTheCutoff) {
  MatrixRX alt(100, 1);
  for (int t = 0; t < 100; ++t) alt(t, 0) = (t % 2) ? 1.0 : -1.0;  // the Nyquist frequency
  const MatrixRX s = gaussian_smooth(alt, 2.0);
  EXPECT_LT(s.middleRows(10, 80).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(GaussianSmooth, ZeroSigmaIsIdentity) {
  MatrixRX x = MatrixRX::Random(10, 3);
  EXPECT_EIGEN_NEAR(gaussian_smooth(x, 0.0), x, 0.0);
}

}  // namespace
}  // namespace keypose
