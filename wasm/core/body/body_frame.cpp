#include "core/body/body_frame.h"

#include <Eigen/Geometry>

#include "core/body/body_model.h"

namespace keypose {

namespace {

template <typename Positions>
Eigen::Vector3d mean_of(const Positions& p, Eigen::Index frame, const std::vector<int>& markers) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int m : markers) sum += p.template block<1, 3>(frame, 3 * m).transpose().template cast<double>();
  return sum / static_cast<double>(markers.size());
}

template <typename Positions>
BodyFrames frames_of(const Positions& p) {
  const BodyModel& model = body_model();
  const Eigen::Index n = p.rows();
  BodyFrames out{MatrixRX(n, 3), MatrixRX(n, 9)};
  Eigen::Matrix3d previous = Eigen::Matrix3d::Identity();
  for (Eigen::Index t = 0; t < n; ++t) {
    const Eigen::Vector3d origin = mean_of(p, t, model.center_markers);
    Eigen::Vector3d z = mean_of(p, t, model.frame_up_markers) - origin;
    Eigen::Vector3d y = mean_of(p, t, model.frame_front_markers) - mean_of(p, t, model.frame_back_markers);
    Eigen::Matrix3d axes = previous;
    if (z.norm() > 1e-9) {
      z.normalize();
      y -= y.dot(z) * z;  // frontal direction made orthogonal to the up axis
      if (y.norm() > 1e-9) {
        y.normalize();
        axes.col(0) = y.cross(z);
        axes.col(1) = y;
        axes.col(2) = z;
      }
    }
    previous = axes;
    out.origin.row(t) = origin.transpose();
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(out.rotation.row(t).data()) = axes;
  }
  return out;
}

template <typename Positions>
MatrixRX to_body_frame_of(const Positions& p, const BodyFrames& frames) {
  MatrixRX out(p.rows(), p.cols());
  const Eigen::Index markers = p.cols() / 3;
  for (Eigen::Index t = 0; t < p.rows(); ++t) {
    const Eigen::Matrix3d axes =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(frames.rotation.row(t).data());
    const Eigen::Vector3d origin = frames.origin.row(t).transpose();
    for (Eigen::Index m = 0; m < markers; ++m)
      out.block<1, 3>(t, 3 * m) =
          (axes.transpose() * (p.template block<1, 3>(t, 3 * m).transpose().template cast<double>() - origin))
              .transpose();
  }
  return out;
}

}  // namespace

BodyFrames body_frames(const MatrixRXf& p) {
  return frames_of(p);
}
BodyFrames body_frames(const MatrixRX& p) {
  return frames_of(p);
}

MatrixRX to_body_frame(const MatrixRXf& p, const BodyFrames& frames) {
  return to_body_frame_of(p, frames);
}
MatrixRX to_body_frame(const MatrixRX& p, const BodyFrames& frames) {
  return to_body_frame_of(p, frames);
}

}  // namespace keypose
