#include "core/lowdim/normalize_motion.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "core/body/body_frame.h"
#include "core/body/body_model.h"
#include "support/test_data.h"

namespace keypose {
namespace {

MatrixRX rest_pose_row() {
  MatrixRX row(1, 3 * kBodyMarkerCount);
  for (int m = 0; m < kBodyMarkerCount; ++m)
    row.block<1, 3>(0, 3 * m) = body_model().markers[m].rest.transpose();
  return row;
}

// A frame: every marker's rest position rotated about Z, scaled, shifted, then (optionally) wobbled per
// marker.
MatrixRX moved(const MatrixRX& rest, double yaw, double scale, const Eigen::Vector3d& shift, double wobble,
               int seed) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  MatrixRX out(rest.rows(), rest.cols());
  for (int m = 0; m < kBodyMarkerCount; ++m) {
    Eigen::Vector3d p = scale * (r * rest.block<1, 3>(0, 3 * m).transpose()) + shift;
    p += wobble *
         Eigen::Vector3d(std::sin(1.3 * m + seed), std::cos(0.7 * m + 2 * seed), std::sin(2.1 * m - seed));
    out.block<1, 3>(0, 3 * m) = p.transpose();
  }
  return out;
}

Eigen::Vector3d at(const MatrixRX& p, int t, int m) {
  return p.block<1, 3>(t, 3 * m).transpose();
}

TEST(NormalizeMotion, AScaledTurnedRestPoseBecomesTheBodyModelAtTheOriginFacingY) {
  const MatrixRX rest = rest_pose_row();
  const MatrixRX frame = moved(rest, 0.8, 1.17, Eigen::Vector3d(2.0, -1.0, 0.3), 0.0, 0);
  auto nr = normalize_motion(frame);
  ASSERT_TRUE(nr.ok()) << nr.error().message;
  const Eigen::Vector3d center = body_model().rest_center();
  for (int m = 0; m < kBodyMarkerCount; ++m)
    EXPECT_LT((at(*nr, 0, m) - (body_model().markers[m].rest - center)).norm(), 1e-9)
        << body_model().markers[m].name;
  // The first frame's body-centre frame is the global frame.
  const BodyFrames frames = body_frames(*nr);
  EXPECT_EIGEN_NEAR(frames.origin.row(0), Eigen::RowVector3d::Zero(), 1e-9);
  Eigen::Matrix<double, 1, 9> identity;
  identity << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  EXPECT_EIGEN_NEAR(frames.rotation.row(0), identity, 1e-9);
}

TEST(NormalizeMotion, KeepsEveryLinkDirectionAndSetsItsLengthExactly) {
  const MatrixRX rest = rest_pose_row();
  MatrixRX motion(3, 3 * kBodyMarkerCount);
  motion.row(0) = moved(rest, 0.3, 0.9, Eigen::Vector3d(1, 2, 0), 0.04, 1);
  motion.row(1) = moved(rest, 0.5, 0.9, Eigen::Vector3d(1.3, 2.1, 0), 0.05, 2);
  motion.row(2) = moved(rest, 1.9, 0.9, Eigen::Vector3d(0.4, 2.6, 0.1), 0.06, 3);
  auto nr = normalize_motion(motion);
  ASSERT_TRUE(nr.ok()) << nr.error().message;
  const BodyModel& model = body_model();
  const BodyFrames original = body_frames(motion);
  const Eigen::Matrix3d r0 =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(original.rotation.row(0).data());
  for (int t = 0; t < 3; ++t) {
    // Nr_P^0: the centre of frame t in the first frame's body frame.
    const Eigen::Vector3d nr_center =
        r0.transpose() * (original.origin.row(t) - original.origin.row(0)).transpose();
    for (int m = 0; m < kBodyMarkerCount; ++m) {
      const BodyMarker& bm = model.markers[m];
      const Eigen::Vector3d g_parent = bm.parent == kBodyCenter
                                           ? Eigen::Vector3d(original.origin.row(t).transpose())
                                           : at(motion, t, bm.parent);
      const Eigen::Vector3d nr_parent = bm.parent == kBodyCenter ? nr_center : at(*nr, t, bm.parent);
      const Eigen::Vector3d link = at(*nr, t, m) - nr_parent;
      EXPECT_NEAR(link.norm(), bm.limb_length, 1e-12) << bm.name << " frame " << t;
      const Eigen::Vector3d direction = r0.transpose() * (at(motion, t, m) - g_parent).normalized();
      EXPECT_LT((link.normalized() - direction).norm(), 1e-12) << bm.name << " frame " << t;
    }
  }
  // Later frames keep their travel: the centre moved 0.3 m along X, 0.1 m along Y in global terms.
  EXPECT_NEAR((at(*nr, 1, 0) - at(*nr, 0, 0)).norm(), (at(motion, 1, 0) - at(motion, 0, 0)).norm(), 0.1);
}

TEST(NormalizeMotion, EachFrameModeRemovesTravelAndHeading) {
  const MatrixRX rest = rest_pose_row();
  MatrixRX motion(2, 3 * kBodyMarkerCount);
  motion.row(0) = moved(rest, 0.0, 1.0, Eigen::Vector3d(0, 0, 0), 0.0, 0);
  motion.row(1) = moved(rest, 2.5, 1.3, Eigen::Vector3d(3, -4, 0), 0.0, 0);
  NormalizeOptions options;
  options.frame = NormalizeFrame::kEachFrame;
  auto nr = normalize_motion(motion, options);
  ASSERT_TRUE(nr.ok());
  EXPECT_EIGEN_NEAR(nr->row(1), nr->row(0), 1e-9);
  // The method's mode keeps the turn: the second frame differs.
  auto kept = normalize_motion(motion);
  ASSERT_TRUE(kept.ok());
  EXPECT_GT((kept->row(1) - kept->row(0)).norm(), 1.0);
}

TEST(NormalizeMotion, ACollapsedLinkKeepsThePreviousDirection) {
  const MatrixRX rest = rest_pose_row();
  MatrixRX motion(2, 3 * kBodyMarkerCount);
  motion.row(0) = rest;
  motion.row(1) = rest;
  const int fin = body_model().index_of("RFIN"), wra = body_model().index_of("RWRA");
  motion.block<1, 3>(1, 3 * fin) = motion.block<1, 3>(1, 3 * wra);  // finger on the wrist marker
  auto nr = normalize_motion(motion);
  ASSERT_TRUE(nr.ok());
  EXPECT_EIGEN_NEAR(nr->row(1), nr->row(0), 1e-12);
}

TEST(NormalizeMotion, RejectsBadShapesAndValues) {
  EXPECT_EQ(normalize_motion(MatrixRX(0, 99)).error().code, ErrorCode::kEmptyInput);
  EXPECT_EQ(normalize_motion(MatrixRX::Zero(3, 98)).error().code, ErrorCode::kInvalidArgument);
  MatrixRX bad = rest_pose_row();
  bad(0, 5) = std::nan("");
  auto r = normalize_motion(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find("non-finite"), std::string::npos);
}

}  // namespace
}  // namespace keypose
