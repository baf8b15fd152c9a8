#include "core/rhythm/track_beats_varying_tempo.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace keypose {
namespace {

// Two doubles (GCC's and clang's vector extension: SSE2 natively, SIMD128 in wasm), lane-wise the same
// arithmetic as two scalars.
using D2 = double __attribute__((vector_size(16)));
using I2 = long long __attribute__((vector_size(16)));
inline D2 load2(const double* p) {
  D2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store2(double* p, D2 v) {
  std::memcpy(p, &v, sizeof v);
}
inline D2 select(I2 mask, D2 yes, D2 no) {
  return (D2)(((I2)yes & mask) | ((I2)no & ~mask));
}

struct Range {
  int first, last;
};

// For each frame k in [k0, count): best[k] = the largest previous_j[k] − cost[j] over j in the ranges (in
// their order), arg[k] = the first j that attains it (a strict >, as one frame's own scan keeps), where
// previous_j[k] is table[j · stride + shift + k] (shift + k0 >= 0). Eight frames at a time in four vector
// registers, so no comparison waits on the one before.
void best_transitions(const double* table, long stride, long shift, const double* cost,
                      const std::vector<Range>& ranges, int k0, int count, double* best, double* arg) {
  int k = k0;
  for (; k + 8 <= count; k += 8) {
    const D2 none = {-1e300, -1e300}, start = {65535.0, 65535.0};
    D2 b0 = none, b1 = none, b2 = none, b3 = none, a0 = start, a1 = start, a2 = start, a3 = start;
    for (const Range& r : ranges)
      for (int j = r.first; j <= r.last; ++j) {
        const double* p = table + (j * stride + shift + k);
        const D2 c = {cost[j], cost[j]}, from = {double(j), double(j)};
        const D2 v0 = load2(p) - c, v1 = load2(p + 2) - c, v2 = load2(p + 4) - c, v3 = load2(p + 6) - c;
        const I2 m0 = (I2)(v0 > b0), m1 = (I2)(v1 > b1), m2 = (I2)(v2 > b2), m3 = (I2)(v3 > b3);
        b0 = select(m0, v0, b0), b1 = select(m1, v1, b1), b2 = select(m2, v2, b2), b3 = select(m3, v3, b3);
        a0 = select(m0, from, a0), a1 = select(m1, from, a1), a2 = select(m2, from, a2),
        a3 = select(m3, from, a3);
      }
    store2(best + k, b0), store2(best + k + 2, b1), store2(best + k + 4, b2), store2(best + k + 6, b3);
    store2(arg + k, a0), store2(arg + k + 2, a1), store2(arg + k + 4, a2), store2(arg + k + 6, a3);
  }
  for (; k + 2 <= count; k += 2) {
    D2 b = {-1e300, -1e300}, a = {65535.0, 65535.0};
    for (const Range& r : ranges)
      for (int j = r.first; j <= r.last; ++j) {
        const D2 c = {cost[j], cost[j]}, from = {double(j), double(j)};
        const D2 v = load2(table + (j * stride + shift + k)) - c;
        const I2 m = (I2)(v > b);
        b = select(m, v, b), a = select(m, from, a);
      }
    store2(best + k, b), store2(arg + k, a);
  }
  for (; k < count; ++k) {
    double b = -1e300, a = 65535.0;
    for (const Range& r : ranges)
      for (int j = r.first; j <= r.last; ++j) {
        const double v = table[j * stride + shift + k] - cost[j];
        if (v > b) b = v, a = j;
      }
    best[k] = b, arg[k] = a;
  }
}

}  // namespace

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
  std::vector<std::vector<Range>> ranges(states);
  std::vector<double> centres = {0.0};
  if (options.level_jump_cost >= 0) centres = {0.0, std::log(2.0), -std::log(2.0)};
  for (int i = 0; i < states; ++i)
    for (double centre : centres) {
      Edges e{states, -1, centre, centre == 0 ? 0 : options.level_jump_cost};
      for (int j = 0; j < states; ++j)
        if (std::abs(std::log(double(interval[i]) / interval[j]) - centre) <=
            (centre == 0 ? options.max_change : options.level_jump_window) + 1e-9)
          e.first = std::min(e.first, j), e.last = std::max(e.last, j);
      if (e.first <= e.last) edges[i].push_back(e), ranges[i].push_back({e.first, e.last});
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
  // depend on one another: they are computed side by side (best_transitions). Each frame still compares the
  // same candidates in the same order as a scan of its own, so the scores and back pointers are those of the
  // frame-by-frame recursion exactly. (Frame by frame, each comparison waited on the one before: in wasm the
  // DP was 38 % of the Chopin piano's trackBeats.)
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
  double arg[kMaxBlock];
  for (int t0 = 0; t0 < n; t0 += block) {
    const int count = std::min(block, n - t0);
    for (int i = 0; i < states; ++i) {
      double* row = &cumulative[static_cast<size_t>(i) * n + t0];
      for (int k = 0; k < count; ++k) row[k] = local[t0 + k] - cost_per_beat;
      // Frames t0 + k with a previous beat to continue from: t − interval ≥ 0 and after the first onset.
      const int k0 = std::max({0, interval[i] - t0, first_onset + 1 - t0});
      if (k0 >= count) continue;
      best_transitions(cumulative.data(), n, static_cast<long>(t0) - interval[i],
                       &change_cost[static_cast<size_t>(i) * states], ranges[i], k0, count, best, arg);
      // A chain that has collected less than it cost (a beat in the silence before the music) is not worth
      // continuing: this beat starts a new one.
      for (int k = k0; k < count; ++k)
        if (best[k] - anchor[i] > 0) {
          row[k] += best[k] - anchor[i];
          back[static_cast<size_t>(t0 + k) * states + i] = static_cast<uint16_t>(arg[k]);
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
