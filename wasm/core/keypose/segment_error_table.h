// The squared error of rebuilding a stretch of motion by linear interpolation between its two end frames, for
// any stretch in O(#columns): prefix sums of the frames, of the frames weighted by their index and of their
// squared norms (the tables behind optimal_keyposes' dynamic programme).
#pragma once

#include <vector>

#include "core/types.h"

namespace keypose {

class SegmentErrorTable {
 public:
  // positions: #frames by #columns (any coordinates; metres for optimal_keyposes). The columns are centred
  // on their mean first (interpolation is affine, so the error does not change) to keep the sums small.
  explicit SegmentErrorTable(const MatrixRX& positions);
  // A body motion's floats: centred in double (the tables are doubles either way).
  explicit SegmentErrorTable(const MatrixRXf& positions);

  // Σ_{t=a..b} ‖p_t − ((1 − u) p_a + u p_b)‖², u = (t − a)/(b − a): the squared distance summed over the
  // frames a..b and every column, for 0 ≤ a < b < #frames (0 for b ≤ a). The end frames are rebuilt
  // exactly, so the errors of consecutive stretches a..b, b..c add up to that of the rebuild through a, b, c.
  double squared_error(int a, int b) const;

  int frames() const { return static_cast<int>(centred_.rows()); }

 private:
  void accumulate();  // centres centred_ (the positions as given) and fills the prefix sums

  MatrixRX centred_;            // #frames by #columns
  MatrixRX sum_;                // (#frames + 1) by #columns: row t = Σ_{s<t} p_s
  MatrixRX index_sum_;          // row t = Σ_{s<t} s·p_s
  std::vector<double> square_;  // [t] = Σ_{s<t} ‖p_s‖²
};

}  // namespace keypose
