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

  // cumulative[t][i]: the best score of a beat sequence whose last beat is at t, reached by interval i.
  // Only the last (longest interval + 1) rows are needed: a ring buffer; the back pointers are kept whole.
  constexpr uint16_t kStart = 0xFFFF;  // a chain starts here
  const int rows = interval.back() + 1;
  std::vector<double> cumulative(static_cast<size_t>(rows) * states);
  std::vector<uint16_t> back(static_cast<size_t>(n) * states, kStart);
  std::vector<double> best_at(n);  // max over states, for the choice of the last beat
  std::vector<uint16_t> best_state(n, 0);
  const double max_local = *std::max_element(local.begin(), local.end());
  double mean_local = 0;
  for (double v : local) mean_local += v;
  const double cost_per_beat = options.beat_cost * mean_local / n;
  bool started = false;  // as in the steady DP: no chain in the leading silence
  for (int t = 0; t < n; ++t) {
    double* row = &cumulative[static_cast<size_t>(t % rows) * states];
    double top = -1e300;
    for (int i = 0; i < states; ++i) {
      const int p = t - interval[i];
      double value = local[t] - cost_per_beat;
      if (started && p >= 0) {
        const double* previous = &cumulative[static_cast<size_t>(p % rows) * states];
        const double* cost = &change_cost[static_cast<size_t>(i) * states];
        double best = -1e300;
        int arg = -1;
        for (const Edges& e : edges[i])
          for (int j = e.first; j <= e.last; ++j) {
            const double v = previous[j] - cost[j];
            if (v > best) best = v, arg = j;
          }
        // A chain that has collected less than it cost (a beat in the silence before the music) is not worth
        // continuing: this beat starts a new one.
        if (best - anchor[i] > 0) {
          value += best - anchor[i];
          back[static_cast<size_t>(t) * states + i] = static_cast<uint16_t>(arg);
        }
      }
      row[i] = value;
      if (value > top) top = value, best_state[t] = static_cast<uint16_t>(i);
    }
    best_at[t] = top;
    if (!started && local[t] > 0.01 * max_local) started = true;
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
