#include "core/body/body_frame.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "core/body/body_model.h"
#include "support/test_data.h"

namespace keypose {
namespace {

MatrixRX rest_pose_rotated(double yaw, const Eigen::Vector3d& shift) {
  const BodyModel& model = body_model();
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  MatrixRX p(1, 3 * kBodyMarkerCount);
  for (int m = 0; m < kBodyMarkerCount; ++m)
    p.block<1, 3>(0, 3 * m) = (r * model.markers[m].rest + shift).transpose();
  return p;
}

TEST(BodyFrame, RestPoseGivesGlobalAxesAtTheWaistCentre) {
  const MatrixRX p = rest_pose_rotated(0, Eigen::Vector3d::Zero());
  const BodyFrames f = body_frames(p);
  EXPECT_EIGEN_NEAR(f.origin.row(0).transpose().eval(), body_model().rest_center(), 1e-12);
  const Eigen::Matrix3d axes =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(f.rotation.row(0).data());
  // The rest pose leans slightly (C7/CLAV are not exactly above the waist centre), so allow a few degrees.
  EXPECT_GT(axes.col(0).x(), 0.99);
  EXPECT_GT(axes.col(1).y(), 0.99);
  EXPECT_GT(axes.col(2).z(), 0.99);
  EXPECT_NEAR(axes.determinant(), 1.0, 1e-12);
}

TEST(BodyFrame, BodyCoordinatesDoNotChangeWhenThePerformerTurnsAndWalks) {
  const MatrixRX a = rest_pose_rotated(0, Eigen::Vector3d::Zero());
  const MatrixRX b = rest_pose_rotated(1.3, Eigen::Vector3d(2.0, -1.0, 0.0));
  const MatrixRX la = to_body_frame(a, body_frames(a));
  const MatrixRX lb = to_body_frame(b, body_frames(b));
  EXPECT_EIGEN_NEAR(la, lb, 1e-12);
}

TEST(BodyFrame, DegenerateFrameKeepsThePreviousAxes) {
  MatrixRX p(2, 3 * kBodyMarkerCount);
  p.row(0) = rest_pose_rotated(0.5, Eigen::Vector3d::Zero()).row(0);
  p.row(1).setZero();  // every marker at one point
  const BodyFrames f = body_frames(p);
  EXPECT_EIGEN_NEAR(f.rotation.row(1), f.rotation.row(0), 0.0);
  EXPECT_TRUE(f.rotation.allFinite());
}

}  // namespace
}  // namespace keypose
