// The weight matrix W of eqs 4.3-4.5: one weight per marker (the recognition's intra-cluster elements),
// increasing with the number of links from the body centre (dissertation 4.4.1 and 4.6).
#pragma once

#include <Eigen/Core>

namespace keypose {

// 33 weights in body-model order: w_i = the marker's level (BodyMarker::level: 1 for the waist and the
// trunk markers linked to the centre, 2 for the next link, ... 6 for the fingers). The method gives only the
// order ("increasing ... considering the number of links"), so the level itself is the simplest weight with
// it.
Eigen::VectorXd marker_level_weights();

}  // namespace keypose
