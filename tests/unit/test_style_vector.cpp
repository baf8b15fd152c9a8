// A segment as a style sample: normalised (posture in each frame's body frame by default) and resampled
// linearly to a fixed number of frames.
#include "core/style/style_vector.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/synth/synthesize_dance.h"
#include "support/test_data.h"

namespace keypose {
namespace {

MatrixRX demo_positions() {
  SynthOptions o;
  o.music = false;
  o.performers = 1;
  o.cycles = 1;
  auto dance = synthesize_dance(o);
  EXPECT_TRUE(dance.ok());
  auto motion = prepare_body_motion(dance->performers[0]);
  EXPECT_TRUE(motion.ok());
  return motion->positions.cast<double>();
}

TEST(StyleVector, EndsAreTheNormalisedEndFramesAndMiddleInterpolates) {
  const MatrixRX p = demo_positions();
  const int start = 100, end = 140;  // 41 frames
  StyleVectorOptions o;
  o.frames = 5;  // samples at 0, 10, 20, 30, 40 frames into the segment
  auto v = style_vector(p, start, end, o);
  ASSERT_TRUE(v.ok()) << v.error().message;
  ASSERT_EQ(v->size(), 5 * 99);
  auto nr = normalize_motion(p.middleRows(start, end - start + 1), o.normalize);
  ASSERT_TRUE(nr.ok());
  for (int l = 0; l < 5; ++l)
    EXPECT_EIGEN_NEAR(Eigen::VectorXd(v->segment(l * 99, 99)), Eigen::VectorXd(nr->row(10 * l).transpose()),
                      1e-12);
  // Four samples over 41 frames: frame 13.33 lies a third of the way from 13 to 14.
  o.frames = 4;
  auto w = style_vector(p, start, end, o);
  ASSERT_TRUE(w.ok());
  const Eigen::VectorXd expected = (nr->row(13) + (nr->row(14) - nr->row(13)) / 3.0).transpose();
  EXPECT_EIGEN_NEAR(Eigen::VectorXd(w->segment(99, 99)), expected, 1e-12);
}

TEST(StyleVector, PostureOnlyByDefaultIgnoresWhereOnTheFloor) {
  // The same segment moved and turned on the floor gives the same sample.
  const MatrixRX p = demo_positions();
  MatrixRX moved = p;
  const double c = std::cos(1.0), s = std::sin(1.0);
  for (Eigen::Index t = 0; t < p.rows(); ++t)
    for (int m = 0; m < 33; ++m) {
      const double x = p(t, 3 * m), y = p(t, 3 * m + 1);
      moved(t, 3 * m) = c * x - s * y + 3.0;
      moved(t, 3 * m + 1) = s * x + c * y - 2.0;
    }
  auto a = style_vector(p, 50, 90);
  auto b = style_vector(moved, 50, 90);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EIGEN_NEAR(*a, *b, 1e-9);
}

TEST(StyleVector, RejectsBadRanges) {
  const MatrixRX p = demo_positions();
  auto outside = style_vector(p, 10, static_cast<int>(p.rows()));
  ASSERT_FALSE(outside.ok());
  EXPECT_EQ(outside.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(outside.error().message.find("frames 10.."), std::string::npos) << outside.error().message;
  EXPECT_EQ(style_vector(p, 20, 20).error().code, ErrorCode::kInvalidArgument);
  StyleVectorOptions one;
  one.frames = 1;
  EXPECT_EQ(style_vector(p, 0, 10, one).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
