#include "core/keypose/find_candidates.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/result.h"

namespace keypose {

CandidateOptions local_candidate_options() {
  CandidateOptions o;
  const KeyposeThresholdDefaults& local = shared_defaults().local;
  o.prime_threshold = local.prime;
  o.height_threshold = local.height;
  o.distance_s = local.distance_s;
  o.interval_s = local.interval_s;
  return o;
}

double energy_unit(const std::vector<double>& energy, const CandidateOptions& options) {
  if (options.scale == EnergyScale::kNone || energy.empty() || !(options.scale_level > 0)) return 1.0;
  double typical = 0;
  if (options.scale == EnergyScale::kMean) {
    for (double e : energy) typical += e;
    typical /= static_cast<double>(energy.size());
  } else {
    std::vector<double> sorted = energy;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    typical = sorted[sorted.size() / 2];
  }
  return std::max(typical, options.still_below) / options.scale_level;
}

namespace {

bool is_local_minimum(const std::vector<double>& e, int t) {
  return t > 0 && t + 1 < static_cast<int>(e.size()) && e[t] <= e[t - 1] && e[t] <= e[t + 1];
}

// The highest value reached walking from t in direction step before the curve drops below e[t], within span.
double side_maximum(const std::vector<double>& e, int t, int step, int span) {
  double highest = e[t];
  const int n = static_cast<int>(e.size());
  for (int k = 1; k <= span; ++k) {
    const int u = t + step * k;
    if (u < 0 || u >= n || e[u] < e[t]) break;
    highest = std::max(highest, e[u]);
  }
  return highest;
}

}  // namespace

Result<std::vector<Candidate>> find_candidates(const std::vector<double>& energy, double fps,
                                               const std::vector<double>& beats_s,
                                               const CandidateOptions& options) {
  if (!(fps > 0) || !std::isfinite(fps))
    return make_error(ErrorCode::kInvalidArgument, "find_candidates: fps must be positive");
  if (!std::isfinite(options.prime_threshold) || !std::isfinite(options.height_threshold) ||
      !(options.distance_s >= 0) || !(options.interval_s >= 0) || !(options.height_span_s >= 0) ||
      !std::isfinite(options.distance_s) || !std::isfinite(options.interval_s))
    return make_error(ErrorCode::kInvalidArgument,
                      "find_candidates: thresholds must be finite and distance/interval/span non-negative");
  for (size_t j = 1; j < beats_s.size(); ++j)
    if (!(beats_s[j] >= beats_s[j - 1]))
      return make_error(ErrorCode::kInvalidArgument,
                        "find_candidates: beat " + std::to_string(j) + " is earlier than the beat before");

  std::vector<Candidate> out;
  const int n = static_cast<int>(energy.size());
  if (n < 3) return out;
  const double unit = energy_unit(energy, options);
  std::vector<double> e(energy.size());
  for (size_t t = 0; t < energy.size(); ++t) e[t] = energy[t] / unit;

  const int distance = static_cast<int>(std::lround(options.distance_s * fps));
  const int interval = static_cast<int>(std::lround(options.interval_s * fps));
  const int span = std::max(1, static_cast<int>(std::lround(options.height_span_s * fps)));
  int previous = -1;  // frame of the previous candidate (Algorithm 1's CandInitiateFlag when -1)
  for (size_t j = 0; j < beats_s.size(); ++j) {
    const double beat_frame = beats_s[j] * fps;
    const int lo = std::max(1, static_cast<int>(std::ceil(beat_frame - distance - 1e-9)));
    const int hi = std::min(n - 2, static_cast<int>(std::floor(beat_frame + distance + 1e-9)));
    int best = -1;
    for (int t = lo; t <= hi; ++t) {
      if (!is_local_minimum(e, t)) continue;
      if (previous >= 0 && t - previous < interval) continue;
      // Lowest minimum; on a tie (a flat hold) the frame nearest the beat.
      if (best < 0 || e[t] < e[best] ||
          (e[t] == e[best] && std::abs(t - beat_frame) < std::abs(best - beat_frame)))
        best = t;
    }
    if (best < 0) continue;
    const double rise = std::min(side_maximum(e, best, -1, span), side_maximum(e, best, +1, span)) - e[best];
    const bool by_prime = e[best] <= options.prime_threshold;
    if (!by_prime && !(rise >= options.height_threshold)) continue;
    out.push_back({best, static_cast<int>(j), e[best], rise, by_prime});
    previous = best;
  }
  return out;
}

}  // namespace keypose
