#include "core/rhythm/beat_scores.h"

#include <algorithm>
#include <cmath>

namespace keypose {
namespace {

std::vector<double> trim(const std::vector<double>& beats, double min_time) {
  std::vector<double> out;
  for (double b : beats)
    if (b >= min_time) out.push_back(b);
  return out;
}

// Maximum one-to-one matching within ± window. For sorted times and one window, matching greedily from the
// left is optimal, so this equals mir_eval's bipartite matching.
int count_hits(const std::vector<double>& ref, const std::vector<double>& est, double window) {
  int hits = 0;
  size_t j = 0;
  for (double r : ref) {
    while (j < est.size() && est[j] < r - window - 1e-12) ++j;
    if (j < est.size() && std::abs(est[j] - r) <= window + 1e-12) {
      ++hits;
      ++j;
    }
  }
  return hits;
}

struct Continuity {
  double longest = 0, total = 0;
};

// mir_eval.beat.continuity for one variation of the annotations.
Continuity continuity(const std::vector<double>& ref, const std::vector<double>& est, double phase_tol,
                      double period_tol) {
  if (ref.size() < 2 || est.size() < 2) return {};
  const size_t n = std::max(ref.size(), est.size());
  std::vector<char> used(ref.size(), 0), success(n, 0);
  for (size_t m = 0; m < est.size(); ++m) {
    size_t nearest = 0;
    for (size_t k = 1; k < ref.size(); ++k)
      if (std::abs(est[m] - ref[k]) < std::abs(est[m] - ref[nearest])) nearest = k;
    if (used[nearest]) continue;
    const double error = std::abs(est[m] - ref[nearest]);
    double ref_interval, est_interval;
    if (m == 0 || nearest == 0) {
      // At the start, look forward.
      ref_interval =
          nearest + 1 < ref.size() ? ref[nearest + 1] - ref[nearest] : ref[nearest] - ref[nearest - 1];
      est_interval = m + 1 < est.size() ? est[m + 1] - est[m] : est[m] - est[m - 1];
    } else {
      ref_interval = ref[nearest] - ref[nearest - 1];
      est_interval = est[m] - est[m - 1];
    }
    double phase, period;
    if (ref_interval == 0) {
      phase = error == 0 ? 1 : INFINITY;
      period = est_interval == 0 ? 0 : INFINITY;
    } else {
      phase = std::abs(error / ref_interval);
      period = std::abs(1 - est_interval / ref_interval);
    }
    if (phase < phase_tol && period < period_tol) {
      used[nearest] = 1;
      success[m] = 1;
    }
  }
  size_t longest = 0, run = 0, total = 0;
  for (size_t m = 0; m < n; ++m) {
    run = success[m] ? run + 1 : 0;
    longest = std::max(longest, run);
    total += success[m];
  }
  return {static_cast<double>(longest) / n, static_cast<double>(total) / n};
}

}  // namespace

BeatScores beat_scores(const std::vector<double>& reference, const std::vector<double>& estimated,
                       const BeatScoreOptions& options) {
  const std::vector<double> ref = trim(reference, options.min_beat_time_s);
  const std::vector<double> est = trim(estimated, options.min_beat_time_s);
  BeatScores s;
  s.reference_count = static_cast<int>(ref.size());
  s.estimated_count = static_cast<int>(est.size());
  if (ref.empty() || est.empty()) return s;

  const int hits = count_hits(ref, est, options.f_window_s);
  s.precision = static_cast<double>(hits) / est.size();
  s.recall = static_cast<double>(hits) / ref.size();
  s.f_measure = hits > 0 ? 2 * s.precision * s.recall / (s.precision + s.recall) : 0;

  // Variations of the annotations: as given, off-beat, double tempo, half tempo (odd and even beats).
  std::vector<double> doubled;
  for (size_t i = 0; i < ref.size(); ++i) {
    doubled.push_back(ref[i]);
    if (i + 1 < ref.size()) doubled.push_back(0.5 * (ref[i] + ref[i + 1]));
  }
  std::vector<double> offbeat, half_odd, half_even;
  for (size_t i = 1; i < doubled.size(); i += 2) offbeat.push_back(doubled[i]);
  for (size_t i = 0; i < ref.size(); ++i) (i % 2 == 0 ? half_odd : half_even).push_back(ref[i]);

  bool first = true;
  const std::vector<const std::vector<double>*> variations = {&ref, &offbeat, &doubled, &half_odd,
                                                              &half_even};
  for (const auto* variation : variations) {
    const Continuity c = continuity(*variation, est, options.phase_tolerance, options.period_tolerance);
    if (first) {
      s.cmlc = c.longest;
      s.cmlt = c.total;
      first = false;
    }
    s.amlc = std::max(s.amlc, c.longest);
    s.amlt = std::max(s.amlt, c.total);
  }
  return s;
}

TempoScores tempo_scores(double estimated_bpm, double reference_bpm, double tolerance) {
  TempoScores s;
  if (!(reference_bpm > 0) || !(estimated_bpm > 0)) return s;
  auto near = [&](double target) { return std::abs(estimated_bpm - target) <= tolerance * target; };
  s.acc1 = near(reference_bpm);
  s.acc2 = s.acc1;
  for (double factor : {2.0, 3.0, 0.5, 1.0 / 3.0}) s.acc2 = s.acc2 || near(reference_bpm * factor);
  return s;
}

}  // namespace keypose
