#include "core/body/assign_by_least_cost.h"

#include <limits>

namespace keypose {

std::vector<int> assign_by_least_cost(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows());
  const int cols = static_cast<int>(cost.cols());
  const double inf = std::numeric_limits<double>::infinity();
  // Potentials u (rows) and v (columns) keep cost - u - v >= 0; index 0 is a virtual row/column (1-based).
  std::vector<double> u(rows + 1, 0.0), v(cols + 1, 0.0);
  std::vector<int> row_of(cols + 1, 0), previous(cols + 1, 0);
  for (int r = 1; r <= rows; ++r) {
    // Grow a shortest augmenting path from row r (Dijkstra on the reduced costs).
    row_of[0] = r;
    int col = 0;
    std::vector<double> slack(cols + 1, inf);
    std::vector<bool> used(cols + 1, false);
    do {
      used[col] = true;
      const int row = row_of[col];
      double delta = inf;
      int next = 0;
      for (int c = 1; c <= cols; ++c) {
        if (used[c]) continue;
        const double reduced = cost(row - 1, c - 1) - u[row] - v[c];
        if (reduced < slack[c]) slack[c] = reduced, previous[c] = col;
        if (slack[c] < delta) delta = slack[c], next = c;
      }
      for (int c = 0; c <= cols; ++c) {
        if (used[c])
          u[row_of[c]] += delta, v[c] -= delta;
        else
          slack[c] -= delta;
      }
      col = next;
    } while (row_of[col] != 0);
    // Flip the path: each column on it takes the row of the column before it.
    while (col != 0) {
      const int before = previous[col];
      row_of[col] = row_of[before];
      col = before;
    }
  }
  std::vector<int> assigned(rows, -1);
  for (int c = 1; c <= cols; ++c)
    if (row_of[c] != 0) assigned[row_of[c] - 1] = c - 1;
  return assigned;
}

}  // namespace keypose
