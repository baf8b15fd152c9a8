#include "core/style/unfold_tensor.h"

#include <algorithm>
#include <cassert>

namespace keypose {
namespace {

// (row, column) of element (i0, i1, i2) in the mode-n unfolding.
void unfolded_position(int mode, const std::array<int, 3>& d, int i0, int i1, int i2, Eigen::Index& row,
                       Eigen::Index& col) {
  if (mode == 0) {
    row = i0;
    col = i1 + static_cast<Eigen::Index>(d[1]) * i2;
  } else if (mode == 1) {
    row = i1;
    col = i0 + static_cast<Eigen::Index>(d[0]) * i2;
  } else {
    row = i2;
    col = i0 + static_cast<Eigen::Index>(d[0]) * i1;
  }
}

}  // namespace

Eigen::MatrixXd unfold_tensor(const Tensor3& t, int mode) {
  assert(mode >= 0 && mode < 3);
  const auto& d = t.dims;
  Eigen::MatrixXd out(d[mode], static_cast<Eigen::Index>(t.size()) / std::max(d[mode], 1));
  Eigen::Index row = 0, col = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        unfolded_position(mode, d, i, j, k, row, col);
        out(row, col) = t(i, j, k);
      }
  return out;
}

Tensor3 fold_tensor(const Eigen::MatrixXd& m, int mode, const std::array<int, 3>& d) {
  assert(mode >= 0 && mode < 3);
  assert(m.rows() == d[mode]);
  assert(m.size() == static_cast<Eigen::Index>(d[0]) * d[1] * d[2]);
  Tensor3 out(d[0], d[1], d[2]);
  Eigen::Index row = 0, col = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        unfolded_position(mode, d, i, j, k, row, col);
        out(i, j, k) = m(row, col);
      }
  return out;
}

}  // namespace keypose
