#include "core/keypose/merge_still_keyposes.h"

#include <algorithm>
#include <cmath>

namespace keypose {
namespace {

// The largest RMS-over-markers distance from frame `from`'s pose over the frames between from and to.
double largest_motion(const MatrixRXf& p, int from, int to) {
  const int step = to >= from ? 1 : -1;
  const double markers = static_cast<double>(p.cols() / 3);
  double largest = 0;
  for (int t = from; t != to + step; t += step)
    largest =
        std::max(largest, (p.row(t).cast<double>() - p.row(from).cast<double>()).squaredNorm() / markers);
  return std::sqrt(largest);
}

}  // namespace

std::vector<Keypose> merge_still_keyposes(const MatrixRXf& positions, const std::vector<Keypose>& keyposes,
                                          double still_m) {
  if (!(still_m > 0) || keyposes.empty() || positions.rows() == 0) return keyposes;
  const int last = static_cast<int>(positions.rows()) - 1;
  auto inside = [&](int f) { return std::clamp(f, 0, last); };
  std::vector<Keypose> out;
  for (const Keypose& k : keyposes) {
    if (!out.empty() && largest_motion(positions, inside(out.back().frame), inside(k.frame)) < still_m)
      continue;  // the same pose, still held
    out.push_back(k);
  }
  while (!out.empty() && largest_motion(positions, inside(out.front().frame), 0) < still_m)
    out.erase(out.begin());
  while (!out.empty() && largest_motion(positions, inside(out.back().frame), last) < still_m) out.pop_back();
  return out;
}

}  // namespace keypose
