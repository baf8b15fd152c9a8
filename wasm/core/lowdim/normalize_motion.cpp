#include "core/lowdim/normalize_motion.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

#include "core/body/body_frame.h"
#include "core/body/body_model.h"

namespace keypose {
namespace {

using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// Markers ordered by level, so that every parent is normalised before its children.
std::vector<int> level_order(const BodyModel& model) {
  std::vector<int> order(model.markers.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return model.markers[a].level < model.markers[b].level; });
  return order;
}

}  // namespace

Result<MatrixRX> normalize_motion(const MatrixRX& p, const NormalizeOptions& options) {
  const BodyModel& model = body_model();
  if (p.rows() == 0) return make_error(ErrorCode::kEmptyInput, "normalize_motion: no frames");
  if (p.cols() != 3 * kBodyMarkerCount)
    return make_error(
        ErrorCode::kInvalidArgument,
        "normalize_motion: positions have " + std::to_string(p.cols()) + " columns, expected 3·33 = 99");
  if (!p.allFinite())
    return make_error(ErrorCode::kInvalidArgument, "normalize_motion: positions contain non-finite values");

  const BodyFrames frames = body_frames(p);
  auto rotation = [&](Eigen::Index t) -> RowMajor3 {
    return Eigen::Map<const RowMajor3>(frames.rotation.row(t).data());
  };
  const RowMajor3 first_axes = rotation(0);
  const Eigen::Vector3d first_origin = frames.origin.row(0).transpose();
  const Eigen::Vector3d rest_center = model.rest_center();

  const std::vector<int> order = level_order(model);
  // Unit link directions in the normalised frame, kept for links that collapse to zero length.
  std::vector<Eigen::Vector3d> last_direction(kBodyMarkerCount);
  for (int m = 0; m < kBodyMarkerCount; ++m) {
    const BodyMarker& marker = model.markers[m];
    const Eigen::Vector3d parent_rest =
        marker.parent == kBodyCenter ? rest_center : model.markers[marker.parent].rest;
    last_direction[m] = (marker.rest - parent_rest).normalized();
  }

  MatrixRX out(p.rows(), p.cols());
  for (Eigen::Index t = 0; t < p.rows(); ++t) {
    // R of eqs 3.2-3.3: the body-centre frame (of the first frame, or of this frame); its inverse maps
    // global link directions into the normalised frame. Nr_P^0 is the centre's position in that frame.
    const bool each = options.frame == NormalizeFrame::kEachFrame;
    const RowMajor3 axes = each ? rotation(t) : first_axes;
    const Eigen::Vector3d center = frames.origin.row(t).transpose();
    const Eigen::Vector3d nr_center =
        each ? Eigen::Vector3d::Zero() : Eigen::Vector3d(axes.transpose() * (center - first_origin));
    for (int m : order) {
      const BodyMarker& marker = model.markers[m];
      const Eigen::Vector3d g_child = p.block<1, 3>(t, 3 * m).transpose();
      const Eigen::Vector3d g_parent = marker.parent == kBodyCenter
                                           ? center
                                           : Eigen::Vector3d(p.block<1, 3>(t, 3 * marker.parent).transpose());
      const Eigen::Vector3d nr_parent =
          marker.parent == kBodyCenter ? nr_center
                                       : Eigen::Vector3d(out.block<1, 3>(t, 3 * marker.parent).transpose());
      const Eigen::Vector3d link = g_child - g_parent;
      const double length = link.norm();
      if (length > 1e-9) last_direction[m] = axes.transpose() * (link / length);
      out.block<1, 3>(t, 3 * m) = (nr_parent + marker.limb_length * last_direction[m]).transpose();
    }
  }
  return out;
}

}  // namespace keypose
