#include "core/style/segment_tasks.h"

#include <map>
#include <string>

namespace keypose {

Result<std::vector<TaskSegment>> segment_tasks(const MatrixRX& p, const std::vector<int>& kp,
                                               const SegmentTaskOptions& options) {
  const int n = static_cast<int>(kp.size());
  if (n < 2)
    return make_error(ErrorCode::kNotEnoughData,
                      "segment_tasks: " + std::to_string(n) + " keyposes make no segment (two are needed)");
  for (int j = 0; j < n; ++j) {
    if (kp[j] < 0 || kp[j] >= p.rows())
      return make_error(ErrorCode::kInvalidArgument,
                        "segment_tasks: keypose " + std::to_string(j) + " at frame " + std::to_string(kp[j]) +
                            " is outside the take's " + std::to_string(p.rows()) + " frames");
    if (j > 0 && kp[j] <= kp[j - 1])
      return make_error(ErrorCode::kInvalidArgument,
                        "segment_tasks: keypose frames are not increasing at " + std::to_string(j));
  }
  if (options.period < 0)
    return make_error(ErrorCode::kInvalidArgument, "segment_tasks: period must not be negative");

  std::vector<TaskSegment> out;
  if (!options.tasks.empty()) {
    if (static_cast<int>(options.tasks.size()) != n - 1)
      return make_error(ErrorCode::kInvalidArgument,
                        "segment_tasks: " + std::to_string(options.tasks.size()) + " tasks given for " +
                            std::to_string(n - 1) + " segments");
    std::map<int, int> seen;
    for (int s = 0; s + 1 < n; ++s) {
      const int task = options.tasks[s];
      if (task < 0)
        return make_error(ErrorCode::kInvalidArgument,
                          "segment_tasks: task of segment " + std::to_string(s) + " is negative");
      out.push_back({kp[s], kp[s + 1], task, seen[task]++});
    }
    return out;
  }

  int period = options.period;
  if (period == 0) {
    auto cycles = find_cycle(p, kp, options.cycle);
    if (!cycles) return make_error(cycles.error().code, "segment_tasks: " + cycles.error().message);
    period = cycles->period;
  }
  for (int s = 0; s + 1 < n; ++s) out.push_back({kp[s], kp[s + 1], s % period, s / period});
  return out;
}

}  // namespace keypose
