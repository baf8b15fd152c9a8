// The optimal one-to-one assignment of rows to columns of a cost matrix (the Hungarian method, with
// potentials).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace keypose {

// cost: #rows by #cols, finite, #rows <= #cols. Returns #rows column indices, each column used at most once,
// whose summed cost is the least of all such assignments. O(#rows² · #cols).
std::vector<int> assign_by_least_cost(const Eigen::MatrixXd& cost);

}  // namespace keypose
