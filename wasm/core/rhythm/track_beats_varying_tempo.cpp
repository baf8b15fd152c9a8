#include "core/rhythm/track_beats_varying_tempo.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace keypose {

VaryingTempoPath track_beats_varying_tempo(const std::vector<double>& local, double period_frames,
                                           const VaryingTempoOptions& options, double shortest_frames,
                                           double longest_frames) {
  VaryingTempoPath path;
  const int n = static_cast<int>(local.size());
  if (n == 0 || !(period_frames >= 1)) return path;

  // The interval states: log-spaced around the period, rounded to frames, duplicates merged.
  std::vector<int> interval;
  const int half = static_cast<int>(std::round(options.range_octaves * options.steps_per_octave));
  for (int j = -half; j <= half; ++j) {
    const int d =
        static_cast<int>(std::round(period_frames * std::exp2(double(j) / options.steps_per_octave)));
    if (d >= 1 && d < n && d >= std::floor(shortest_frames) && d <= std::ceil(longest_frames) &&
        (interval.empty() || d > interval.back()))
      interval.push_back(d);
  }
  if (interval.empty()) return path;
  const int states = static_cast<int>(interval.size());
  std::vector<double> anchor(states);  // tempo_weight · ln²(d / period)
  for (int i = 0; i < states; ++i) {
    const double l = std::log(interval[i] / period_frames);
    anchor[i] = options.tempo_weight * l * l;
  }
  // Edges j -> i (previous interval j, this one i): a change of ln(interval) within max_change of 0, and,
  // when level_jump_cost >= 0, of ±ln 2 (the pulse doubles or halves: a change of metrical level), each a
  // range of j.
  struct Edges {
    int first, last;
    double centre, extra;  // the change costs change_weight · (ln(d_i / d_j) − centre)² + extra
  };
  std::vector<std::vector<Edges>> edges(states);
  std::vector<double> centres = {0.0};
  if (options.level_jump_cost >= 0) centres = {0.0, std::log(2.0), -std::log(2.0)};
  for (int i = 0; i < states; ++i)
    for (double centre : centres) {
      Edges e{states, -1, centre, centre == 0 ? 0 : options.level_jump_cost};
      for (int j = 0; j < states; ++j)
        if (std::abs(std::log(double(interval[i]) / interval[j]) - centre) <=
            (centre == 0 ? options.max_change : options.level_jump_window) + 1e-9)
          e.first = std::min(e.first, j), e.last = std::max(e.last, j);
      if (e.first <= e.last) edges[i].push_back(e);
    }
  std::vector<double> change_cost(static_cast<size_t>(states) * states, 1e300);
  for (int i = 0; i < states; ++i)
    for (const Edges& e : edges[i])
      for (int j = e.first; j <= e.last; ++j) {
        const double l = std::log(double(interval[i]) / interval[j]) - e.centre;
        double& c = change_cost[static_cast<size_t>(i) * states + j];
        c = std::min(c, options.change_weight * l * l + e.extra);
      }

  // cumulative[i][t]: the best score of a beat sequence whose last beat is at t, reached by interval i. A
  // beat at t looks back at least the shortest interval, so the frames of a block shorter than that do not
  // depend on one another: they are computed together, frame by frame in the innermost loop, which vectorises
  // (each frame still compares the same candidates in the same order as a scan of its own, so the scores and
  // back pointers are those of frame-by-frame recursion exactly).
  constexpr uint16_t kStart = 0xFFFF;  // a chain starts here
  std::vector<double> cumulative(static_cast<size_t>(states) * n);
  std::vector<uint16_t> back(static_cast<size_t>(n) * states, kStart);
  std::vector<double> best_at(n);  // max over states, for the choice of the last beat
  std::vector<uint16_t> best_state(n, 0);
  const double max_local = *std::max_element(local.begin(), local.end());
  double mean_local = 0;
  for (double v : local) mean_local += v;
  const double cost_per_beat = options.beat_cost * mean_local / n;
  // As in the steady DP, no chain in the leading silence: frame t continues one only after the first frame
  // above 1 % of the maximum.
  int first_onset = 0;
  while (first_onset < n && !(local[first_onset] > 0.01 * max_local)) ++first_onset;
  constexpr int kMaxBlock = 64;
  const int block = std::clamp(interval.front(), 1, kMaxBlock);
  double best[kMaxBlock];
  uint16_t arg[kMaxBlock];
  for (int t0 = 0; t0 < n; t0 += block) {
    const int count = std::min(block, n - t0);
    for (int i = 0; i < states; ++i) {
      double* row = &cumulative[static_cast<size_t>(i) * n + t0];
      for (int k = 0; k < count; ++k) row[k] = local[t0 + k] - cost_per_beat;
      // Frames t0 + k with a previous beat to continue from: t − interval ≥ 0 and after the first onset.
      const int k0 = std::max({0, interval[i] - t0, first_onset + 1 - t0});
      if (k0 >= count) continue;
      for (int k = k0; k < count; ++k) best[k] = -1e300, arg[k] = kStart;
      const double* cost = &change_cost[static_cast<size_t>(i) * states];
      for (const Edges& e : edges[i])
        for (int j = e.first; j <= e.last; ++j) {
          const double* __restrict previous = &cumulative[static_cast<size_t>(j) * n + t0 - interval[i]];
          const double c = cost[j];
          const uint16_t jj = static_cast<uint16_t>(j);
          for (int k = k0; k < count; ++k) {
            const double v = previous[k] - c;
            const bool better = v > best[k];
            best[k] = better ? v : best[k];
            arg[k] = better ? jj : arg[k];
          }
        }
      // A chain that has collected less than it cost (a beat in the silence before the music) is not worth
      // continuing: this beat starts a new one.
      for (int k = k0; k < count; ++k)
        if (best[k] - anchor[i] > 0) {
          row[k] += best[k] - anchor[i];
          back[static_cast<size_t>(t0 + k) * states + i] = arg[k];
        }
    }
    for (int k = 0; k < count; ++k) {
      double top = -1e300;
      for (int i = 0; i < states; ++i) {
        const double value = cumulative[static_cast<size_t>(i) * n + t0 + k];
        if (value > top) top = value, best_state[t0 + k] = static_cast<uint16_t>(i);
      }
      best_at[t0 + k] = top;
    }
  }

  // The last beat: the best end among the last longest-interval frames (every chain could have reached them;
  // as the Viterbi path's best final state). Beats cost, so a chain does not run on into trailing silence.
  const int tail = std::max(0, n - 1 - interval.back());
  const int end = static_cast<int>(std::max_element(best_at.begin() + tail, best_at.end()) - best_at.begin());
  path.score = best_at[end];
  int t = end, i = best_state[end];
  while (true) {
    path.frames.push_back(t);
    const uint16_t previous = back[static_cast<size_t>(t) * states + i];
    if (previous == kStart) break;
    t -= interval[i];
    i = previous;
  }
  std::reverse(path.frames.begin(), path.frames.end());
  return path;
}

}  // namespace keypose
