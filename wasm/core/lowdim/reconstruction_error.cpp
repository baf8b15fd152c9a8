#include "core/lowdim/reconstruction_error.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "core/body/body_model.h"

namespace keypose {
namespace {

// Marker m of a frame row (x, y, z contiguous: MatrixRX is row-major).
Eigen::Map<const Eigen::Vector3d> marker(const double* row, int m) {
  return Eigen::Map<const Eigen::Vector3d>(row + 3 * m);
}

Eigen::Vector3d mean_of(const double* row, const std::vector<int>& markers) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int m : markers) sum += marker(row, m);
  return sum / static_cast<double>(markers.size());
}

// Σ of the markers' 3D distances between two frame rows, and the largest.
void marker_distances(const double* a, const double* b, double& sum, double& max) {
  for (int m = 0; m < kBodyMarkerCount; ++m) {
    const double dx = a[3 * m] - b[3 * m], dy = a[3 * m + 1] - b[3 * m + 1], dz = a[3 * m + 2] - b[3 * m + 2];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    sum += d;
    max = std::max(max, d);
  }
}

}  // namespace

Result<ReconstructionError> reconstruction_error(const MatrixRX& original, const MatrixRX& rebuilt) {
  if (original.rows() != rebuilt.rows() || original.cols() != rebuilt.cols())
    return make_error(ErrorCode::kInvalidArgument,
                      "reconstruction_error: original is " + std::to_string(original.rows()) + " by " +
                          std::to_string(original.cols()) + ", rebuilt " + std::to_string(rebuilt.rows()) +
                          " by " + std::to_string(rebuilt.cols()));
  if (original.cols() != 3 * kBodyMarkerCount)
    return make_error(
        ErrorCode::kInvalidArgument,
        "reconstruction_error: positions are " + std::to_string(original.cols()) + " wide, expected 3·33");
  if (original.rows() == 0) return make_error(ErrorCode::kEmptyInput, "reconstruction_error: no frames");

  const BodyModel& model = body_model();
  ReconstructionError out;
  double marker_sum = 0;
  for (Eigen::Index t = 0; t < original.rows(); ++t) {
    const double* a = original.row(t).data();
    const double* b = rebuilt.row(t).data();
    for (const EndEffector& e : model.end_effectors)
      out.end_effector_accumulated_mm += (mean_of(a, e.markers) - mean_of(b, e.markers)).norm();
    marker_distances(a, b, marker_sum, out.marker_max_mm);
  }
  const double frames = static_cast<double>(original.rows());
  out.end_effector_accumulated_mm *= 1000;
  out.end_effector_mean_mm = out.end_effector_accumulated_mm / (frames * model.end_effectors.size());
  out.marker_mean_mm = 1000 * marker_sum / (frames * kBodyMarkerCount);
  out.marker_max_mm *= 1000;
  return out;
}

// Calls f(frame, marker, relative deviation) for every link.
template <typename F>
static void for_each_link_deviation(const MatrixRX& p, F&& f) {
  assert(p.cols() == 3 * kBodyMarkerCount);
  const BodyModel& model = body_model();
  for (Eigen::Index t = 0; t < p.rows(); ++t) {
    const double* row = p.row(t).data();
    const Eigen::Vector3d center = mean_of(row, model.center_markers);
    for (int m = 0; m < kBodyMarkerCount; ++m) {
      const BodyMarker& bm = model.markers[m];
      const double length = bm.parent == kBodyCenter ? (marker(row, m) - center).norm()
                                                     : (marker(row, m) - marker(row, bm.parent)).norm();
      f(t, m, (length - bm.limb_length) / bm.limb_length);
    }
  }
}

MatrixRX link_length_deviation(const MatrixRX& p) {
  MatrixRX out(p.rows(), kBodyMarkerCount);
  for_each_link_deviation(p, [&](Eigen::Index t, int m, double d) { out(t, m) = d; });
  return out;
}

double mean_link_length_deviation(const MatrixRX& p) {
  double sum = 0;
  for_each_link_deviation(p, [&](Eigen::Index, int, double d) { sum += std::abs(d); });
  return p.rows() > 0 ? sum / (static_cast<double>(p.rows()) * kBodyMarkerCount) : 0.0;
}

}  // namespace keypose
