#include "core/lowdim/eigen_space_points.h"

#include <algorithm>

#include "core/lowdim/reconstruct_motion.h"

namespace keypose {

Result<MatrixRX> eigen_space_points(const EigenPrototype& prototype, const MatrixRX& poses) {
  // Approach 2 with dims 1 already gives (x1, y1, z1): project_motion orders its coefficients by axis.
  const int dims = prototype.approach == PrototypeApproach::kJoint ? std::min(3, prototype.max_dims()) : 1;
  if (dims < 1)
    return make_error(ErrorCode::kInvalidArgument, "eigen_space_points: the prototype has no components");
  auto coefficients = project_motion(prototype, poses, dims);
  if (!coefficients) return coefficients.error();
  MatrixRX out = MatrixRX::Zero(poses.rows(), 3);
  out.leftCols(coefficients->cols()) = *coefficients;
  return out;
}

std::array<std::string, 3> eigen_space_axis_names(PrototypeApproach approach) {
  if (approach == PrototypeApproach::kJoint) return {"c1", "c2", "c3"};
  return {"x1", "y1", "z1"};
}

}  // namespace keypose
