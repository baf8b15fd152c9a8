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

  // Per-marker data hoisted out of the frame loop (this runs for every frame of every take).
  std::vector<int> parents(kBodyMarkerCount);
  std::vector<double> lengths(kBodyMarkerCount);
  for (int m = 0; m < kBodyMarkerCount; ++m) {
    parents[m] = model.markers[m].parent;
    lengths[m] = model.markers[m].limb_length;
  }
  const bool each = options.frame == NormalizeFrame::kEachFrame;
  MatrixRX out(p.rows(), p.cols());
  for (Eigen::Index t = 0; t < p.rows(); ++t) {
    // R of eqs 3.2-3.3: the body-centre frame (of the first frame, or of this frame); its inverse (transpose)
    // maps global link directions into the normalised frame. Nr_P^0 is the centre's position in that frame.
    const Eigen::Matrix3d inverse = (each ? rotation(t) : first_axes).transpose();
    const Eigen::Vector3d center = frames.origin.row(t).transpose();
    const Eigen::Vector3d nr_center =
        each ? Eigen::Vector3d::Zero() : Eigen::Vector3d(inverse * (center - first_origin));
    const double* g = p.row(t).data();
    double* nr = out.row(t).data();
    for (int m : order) {
      const int parent = parents[m];
      const Eigen::Map<const Eigen::Vector3d> g_child(g + 3 * m);
      const Eigen::Vector3d link =
          parent == kBodyCenter
              ? Eigen::Vector3d(g_child - center)
              : Eigen::Vector3d(g_child - Eigen::Map<const Eigen::Vector3d>(g + 3 * parent));
      const double length = link.norm();
      if (length > 1e-9) last_direction[m] = inverse * (link / length);
      const Eigen::Vector3d nr_parent =
          parent == kBodyCenter ? nr_center
                                : Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(nr + 3 * parent));
      Eigen::Map<Eigen::Vector3d>(nr + 3 * m) = nr_parent + lengths[m] * last_direction[m];
    }
  }
  return out;
}

}  // namespace keypose
