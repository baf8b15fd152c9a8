#include "core/style/marker_level_weights.h"

#include "core/body/body_model.h"

namespace keypose {

Eigen::VectorXd marker_level_weights() {
  const BodyModel& model = body_model();
  Eigen::VectorXd w(kBodyMarkerCount);
  for (int m = 0; m < kBodyMarkerCount; ++m) w[m] = model.markers[m].level;
  return w;
}

}  // namespace keypose
