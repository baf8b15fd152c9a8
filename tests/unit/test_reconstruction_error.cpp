#include "core/lowdim/reconstruction_error.h"

#include <gtest/gtest.h>

#include "core/body/body_model.h"
#include "core/lowdim/normalize_motion.h"

namespace keypose {
namespace {

MatrixRX rest_frames(int frames) {
  MatrixRX out(frames, 3 * kBodyMarkerCount);
  for (int t = 0; t < frames; ++t)
    for (int m = 0; m < kBodyMarkerCount; ++m)
      out.block<1, 3>(t, 3 * m) = body_model().markers[m].rest.transpose();
  return out;
}

TEST(ReconstructionError, EndEffectorErrorIsTheSummedDistanceOfHandsAndFeetInMillimetres) {
  const MatrixRX original = rest_frames(10);
  MatrixRX rebuilt = original;
  // Move the whole right hand 3 cm along X in every frame, and one left-foot marker 9 cm in frame 0.
  const BodyModel& model = body_model();
  for (const char* name : {"RWRA", "RWRB", "RFIN"})
    for (int t = 0; t < 10; ++t) rebuilt(t, 3 * model.index_of(name)) += 0.03;
  rebuilt(0, 3 * model.index_of("LTOE") + 2) += 0.09;  // the left foot's mean moves 3 cm
  auto e = reconstruction_error(original, rebuilt);
  ASSERT_TRUE(e.ok()) << e.error().message;
  EXPECT_NEAR(e->end_effector_accumulated_mm, 10 * 30.0 + 30.0, 1e-6);
  EXPECT_NEAR(e->end_effector_mean_mm, 330.0 / 40, 1e-9);
  EXPECT_NEAR(e->marker_mean_mm, (30 * 30.0 + 90.0) / (10 * 33), 1e-9);
  EXPECT_NEAR(e->marker_max_mm, 90.0, 1e-9);
  EXPECT_EQ(reconstruction_error(original, original)->end_effector_accumulated_mm, 0.0);
}

TEST(ReconstructionError, RejectsMismatchedShapes) {
  EXPECT_EQ(reconstruction_error(rest_frames(3), rest_frames(4)).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(reconstruction_error(MatrixRX::Zero(2, 6), MatrixRX::Zero(2, 6)).error().code,
            ErrorCode::kInvalidArgument);
  EXPECT_EQ(reconstruction_error(rest_frames(0), rest_frames(0)).error().code, ErrorCode::kEmptyInput);
}

TEST(LinkLengthDeviation, ZeroForTheBodyModelAndRelativeForAStretchedLink) {
  MatrixRX p = rest_frames(2);
  const BodyModel& model = body_model();
  const int elb = model.index_of("RELB"), wra = model.index_of("RWRA");
  // Frame 1: the forearm marker RWRA moved to twice its distance from the elbow.
  const Eigen::Vector3d elbow = model.markers[elb].rest, wrist = model.markers[wra].rest;
  p.block<1, 3>(1, 3 * wra) = (elbow + 2 * (wrist - elbow)).transpose();
  const MatrixRX d = link_length_deviation(p);
  ASSERT_EQ(d.rows(), 2);
  ASSERT_EQ(d.cols(), kBodyMarkerCount);
  EXPECT_LT(d.row(0).cwiseAbs().maxCoeff(), 1e-9);  // limb lengths are the rest pose's distances
  EXPECT_NEAR(d(1, wra), 1.0, 1e-9);
  // Its child RFIN now sits far from the moved wrist marker.
  EXPECT_GT(std::abs(d(1, model.index_of("RFIN"))), 0.5);
  EXPECT_NEAR(mean_link_length_deviation(p), d.cwiseAbs().mean(), 1e-12);
}

TEST(LinkLengthDeviation, ANormalisedMotionKeepsEveryMarkerToMarkerLink) {
  MatrixRX p = rest_frames(3);
  p.row(1) *= 1.2;
  p.row(2).array() += Eigen::ArrayXd::LinSpaced(99, 0, 0.05).transpose();
  auto nr = normalize_motion(p);
  ASSERT_TRUE(nr.ok());
  const MatrixRX d = link_length_deviation(*nr);
  for (int m = 0; m < kBodyMarkerCount; ++m)
    if (body_model().markers[m].parent != kBodyCenter) EXPECT_LT(d.col(m).cwiseAbs().maxCoeff(), 1e-9) << m;
}

}  // namespace
}  // namespace keypose
