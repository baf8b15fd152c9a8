#include "core/keypose/keypose_accuracy.h"

#include <algorithm>
#include <cmath>

namespace keypose {

namespace {

// Precision, recall and F from the counts (0 where a count is 0).
AccuracyScores with_ratios(AccuracyScores s) {
  if (s.extracted_count > 0) s.precision = static_cast<double>(s.matched) / s.extracted_count;
  if (s.reference_count > 0) s.recall = static_cast<double>(s.matched) / s.reference_count;
  if (s.precision + s.recall > 0) s.f_measure = 2 * s.precision * s.recall / (s.precision + s.recall);
  return s;
}

}  // namespace

AccuracyScores keypose_accuracy(const std::vector<double>& reference_s,
                                const std::vector<double>& extracted_s, double tolerance_s) {
  std::vector<double> r = reference_s, e = extracted_s;
  std::sort(r.begin(), r.end());
  std::sort(e.begin(), e.end());
  AccuracyScores s;
  s.reference_count = static_cast<int>(r.size());
  s.extracted_count = static_cast<int>(e.size());
  size_t i = 0, j = 0;
  while (i < r.size() && j < e.size()) {
    if (std::abs(r[i] - e[j]) <= tolerance_s) {
      ++s.matched;
      ++i;
      ++j;
    } else if (e[j] < r[i]) {
      ++j;
    } else {
      ++i;
    }
  }
  return with_ratios(s);
}

AccuracyScores pool_accuracy(const AccuracyScores& a, const AccuracyScores& b) {
  AccuracyScores s;
  s.reference_count = a.reference_count + b.reference_count;
  s.extracted_count = a.extracted_count + b.extracted_count;
  s.matched = a.matched + b.matched;
  return with_ratios(s);
}

namespace {

std::vector<double> times_of(const std::vector<Candidate>& c, double fps) {
  std::vector<double> t;
  for (const Candidate& k : c) t.push_back(k.frame / fps);
  return t;
}

std::vector<double> times_of(const std::vector<Keypose>& k) {
  std::vector<double> t;
  for (const Keypose& p : k) t.push_back(p.time_s);
  return t;
}

}  // namespace

Result<std::vector<SweepRow>> sweep_thresholds(const EnergyCurves& energy, const std::vector<double>& beats_s,
                                               const std::vector<double>& reference_s,
                                               const KeyposeOptions& base, const SweepOptions& sweep) {
  auto local = find_candidates(energy.local, energy.fps, beats_s, base.local);
  if (!local) return local.error();
  std::vector<std::pair<double, double>> pairs;
  for (double p : sweep.primes)
    for (double h : sweep.heights) pairs.emplace_back(p, h);
  for (double h : sweep.heights_at_base_prime) pairs.emplace_back(base.global.prime_threshold, h);

  std::vector<SweepRow> rows;
  for (const auto& [prime, height] : pairs) {
    CandidateOptions g = base.global;
    g.prime_threshold = prime;
    g.height_threshold = height;
    auto global = find_candidates(energy.global, energy.fps, beats_s, g);
    if (!global) return global.error();
    SweepRow row;
    row.prime_threshold = prime;
    row.height_threshold = height;
    row.global_only = keypose_accuracy(reference_s, times_of(*global, energy.fps), sweep.tolerance_s);
    row.combined = keypose_accuracy(reference_s, times_of(select_keyposes(*global, *local, energy.fps)),
                                    sweep.tolerance_s);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace keypose
