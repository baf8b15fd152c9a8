#include "core/lowdim/find_cycle.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/lowdim/normalize_motion.h"

namespace keypose {

Result<DanceCycles> find_cycle(const MatrixRX& p, const std::vector<int>& kp, const CycleOptions& options) {
  const int n = static_cast<int>(kp.size());
  if (options.min_period < 1)
    return make_error(ErrorCode::kInvalidArgument, "find_cycle: min_period must be at least 1");
  if (n < 2 * options.min_period)
    return make_error(ErrorCode::kNotEnoughData, "find_cycle: " + std::to_string(n) +
                                                     " keyposes cannot show a repeating cycle of at least " +
                                                     std::to_string(options.min_period));
  for (int j = 0; j < n; ++j) {
    if (kp[j] < 0 || kp[j] >= p.rows())
      return make_error(ErrorCode::kInvalidArgument,
                        "find_cycle: keypose " + std::to_string(j) + " at frame " + std::to_string(kp[j]) +
                            " is outside the take's " + std::to_string(p.rows()) + " frames");
    if (j > 0 && kp[j] <= kp[j - 1])
      return make_error(ErrorCode::kInvalidArgument,
                        "find_cycle: keypose frames are not increasing at " + std::to_string(j));
  }
  MatrixRX poses(n, p.cols());
  for (int j = 0; j < n; ++j) poses.row(j) = p.row(kp[j]);
  NormalizeOptions posture;
  posture.frame = NormalizeFrame::kEachFrame;
  auto normalised = normalize_motion(poses, posture);
  if (!normalised) return normalised.error();

  const double markers = static_cast<double>(p.cols()) / 3;
  auto distance = [&](int a, int b) {
    return (normalised->row(a) - normalised->row(b)).norm() / std::sqrt(markers);
  };
  double all_pairs = 0;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) all_pairs += distance(a, b);
  all_pairs /= n * (n - 1) / 2.0;
  if (!(all_pairs > 0))
    return make_error(ErrorCode::kNotEnoughData, "find_cycle: every keypose has the same posture");

  const int max_period = options.max_period > 0 ? std::min(options.max_period, n / 2) : n / 2;
  DanceCycles out;
  out.scores.assign(max_period + 1, std::numeric_limits<double>::quiet_NaN());
  double best = std::numeric_limits<double>::infinity();
  for (int period = options.min_period; period <= max_period; ++period) {
    double sum = 0;
    for (int j = 0; j + period < n; ++j) sum += distance(j, j + period);
    out.scores[period] = sum / (n - period) / all_pairs;
    best = std::min(best, out.scores[period]);
  }
  if (!std::isfinite(best))
    return make_error(ErrorCode::kNotEnoughData, "find_cycle: no period between " +
                                                     std::to_string(options.min_period) + " and " +
                                                     std::to_string(max_period) + " keyposes");
  for (int period = options.min_period; period <= max_period; ++period)
    if (out.scores[period] <= best + options.tolerance) {
      out.period = period;
      out.score = out.scores[period];
      break;
    }
  if (options.max_score > 0 && out.score > options.max_score) {
    char score[16], limit[16];
    std::snprintf(score, sizeof score, "%.2f", out.score);
    std::snprintf(limit, sizeof limit, "%.2f", options.max_score);
    return make_error(ErrorCode::kNotEnoughData,
                      "find_cycle: the keyposes do not repeat (the best period, " +
                          std::to_string(out.period) + " keyposes, scores " + score + ", above " + limit +
                          "; 0 is an exact repeat, 1 no more alike than any two keyposes): mark the dance "
                          "cycle by hand (Eigen motion view: Start here / End here)");
  }
  for (int c = 0; (c + 1) * out.period < n; ++c) {
    out.start_keyposes.push_back(c * out.period);
    out.cycles.push_back({kp[c * out.period], kp[(c + 1) * out.period]});
  }
  return out;
}

}  // namespace keypose
