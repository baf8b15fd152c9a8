#include "core/keypose/optimal_keyposes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/keypose/segment_error_table.h"

namespace keypose {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxSegments = 4e5;  // table entries: ~0.3 s natively at 99 columns

// The frames a beat's keypose may take: within Diff_Dt of the beat, inside the take's inner frames; where
// two windows overlap, each frame belongs to the nearer beat.
struct Window {
  int beat = 0, centre = 0, lo = 0, hi = 0;
};

std::vector<Window> beat_windows(int frames, double fps, const std::vector<double>& beats_s, int distance) {
  std::vector<Window> out;
  for (size_t j = 0; j < beats_s.size(); ++j) {
    Window w;
    w.beat = static_cast<int>(j);
    w.centre = static_cast<int>(std::lround(beats_s[j] * fps));
    w.lo = std::max(1, w.centre - distance);
    w.hi = std::min(frames - 2, w.centre + distance);
    if (!out.empty() && w.lo <= out.back().hi) {
      const int middle = (out.back().centre + w.centre) / 2;
      out.back().hi = std::min(out.back().hi, middle);
      w.lo = std::max(w.lo, middle + 1);
      if (out.back().hi < out.back().lo) out.pop_back();
    }
    if (w.lo <= w.hi) out.push_back(w);
  }
  return out;
}

// The DP's nodes: the take's first frame, `per_window` frames spread over every window, its last frame.
struct Nodes {
  std::vector<int> frame, window;  // window: index into the windows (-1 first frame, #windows last frame)
};

Nodes dp_nodes(const std::vector<Window>& windows, int frames, int per_window,
               const std::vector<int>& extra) {
  Nodes n;
  n.frame.push_back(0);
  n.window.push_back(-1);
  for (size_t w = 0; w < windows.size(); ++w) {
    const Window& win = windows[w];
    std::vector<int> in_window;
    for (int i = 0; i < per_window; ++i)
      in_window.push_back(per_window == 1
                              ? std::clamp(win.centre, win.lo, win.hi)
                              : win.lo + static_cast<int>(std::lround(static_cast<double>(i) *
                                                                      (win.hi - win.lo) / (per_window - 1))));
    for (int f : extra)
      if (f >= win.lo && f <= win.hi) in_window.push_back(f);
    std::sort(in_window.begin(), in_window.end());
    in_window.erase(std::unique(in_window.begin(), in_window.end()), in_window.end());
    for (int f : in_window) {
      n.frame.push_back(f);
      n.window.push_back(static_cast<int>(w));
    }
  }
  n.frame.push_back(frames - 1);
  n.window.push_back(static_cast<int>(windows.size()));
  return n;
}

// Segment costs seg[j·W + w − 1] of the stretch from node j − w to node j (w = 1..W), infinite where the two
// nodes are in the same window.
std::vector<double> segment_costs(const SegmentErrorTable& table, const Nodes& n, int span) {
  const int count = static_cast<int>(n.frame.size());
  std::vector<double> seg(static_cast<size_t>(count) * span, kInf);
  for (int j = 1; j < count; ++j)
    for (int w = 1; w <= span && j - w >= 0; ++w)
      if (n.window[j - w] < n.window[j])
        seg[static_cast<size_t>(j) * span + w - 1] = table.squared_error(n.frame[j - w], n.frame[j]);
  return seg;
}

// The DP's layers: layer k holds, for every node, the least error of reaching it with k keyposes and the
// step back that achieves it. total(k) closes the rebuild at the last frame.
class Layers {
 public:
  Layers(const Nodes& n, std::vector<double> seg, int span)
      : nodes_(static_cast<int>(n.frame.size())), span_(span), seg_(std::move(seg)) {
    cost_.assign(static_cast<size_t>(nodes_), kInf);
    cost_[0] = 0;  // zero keyposes: only the first frame is reached
  }

  void add_layer() {
    std::vector<double> next(static_cast<size_t>(nodes_), kInf);
    std::vector<int> step(static_cast<size_t>(nodes_), 0);
    for (int j = 1; j + 1 < nodes_; ++j) best_into(j, next[j], step[j]);
    cost_ = std::move(next);
    steps_.push_back(std::move(step));
  }

  double total() const {
    double e;
    int w;
    best_into(nodes_ - 1, e, w);
    return e;
  }

  int keyposes() const { return static_cast<int>(steps_.size()); }

  // The nodes of the best rebuild with the current number of keyposes, in order.
  std::vector<int> trace() const {
    double e;
    int w;
    best_into(nodes_ - 1, e, w);
    std::vector<int> out(steps_.size());
    int j = nodes_ - 1 - w;
    for (size_t k = steps_.size(); k-- > 0;) {
      out[k] = j;
      j -= steps_[k][static_cast<size_t>(j)];
    }
    return out;
  }

 private:
  void best_into(int j, double& best, int& step) const {
    best = kInf;
    step = 0;
    for (int w = 1; w <= span_ && j - w >= 0; ++w) {
      const double e = cost_[static_cast<size_t>(j - w)] + seg_[static_cast<size_t>(j) * span_ + w - 1];
      if (e < best) {
        best = e;
        step = w;
      }
    }
  }

  int nodes_, span_;
  std::vector<double> seg_, cost_;
  std::vector<std::vector<int>> steps_;  // [k − 1][node]
};

// Moves each keypose to the best frame of its window with its neighbours held, until none moves.
void refine(const SegmentErrorTable& table, const std::vector<Window>& windows, std::vector<int>& frames,
            const std::vector<int>& window_of) {
  const int k = static_cast<int>(frames.size()), last = table.frames() - 1;
  for (int pass = 0; pass < 20; ++pass) {
    bool moved = false;
    for (int i = 0; i < k; ++i) {
      const int before = i > 0 ? frames[i - 1] : 0, after = i + 1 < k ? frames[i + 1] : last;
      const Window& w = windows[static_cast<size_t>(window_of[i])];
      int best = frames[i];
      double best_e = table.squared_error(before, best) + table.squared_error(best, after);
      for (int f = std::max(w.lo, before + 1); f <= std::min(w.hi, after - 1); ++f) {
        const double e = table.squared_error(before, f) + table.squared_error(f, after);
        if (e < best_e) {
          best_e = e;
          best = f;
        }
      }
      moved = moved || best != frames[i];
      frames[i] = best;
    }
    if (!moved) break;
  }
}

std::string mm(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

}  // namespace

Result<OptimalKeyposes> optimal_keyposes(const BodyMotion& motion, const BeatGrid& beats,
                                         const OptimalKeyposeOptions& options) {
  const MatrixRXf& p = motion.positions;
  const int n = static_cast<int>(p.rows());
  if (p.cols() == 0 || p.cols() % 3 != 0)
    return make_error(
        ErrorCode::kInvalidArgument,
        "optimal_keyposes: positions have " + std::to_string(p.cols()) + " columns, expected 3·#markers");
  if (n < 3)
    return make_error(ErrorCode::kNotEnoughData,
                      "optimal_keyposes: " + std::to_string(n) + " frames, need at least 3");
  if (!(motion.fps > 0) || !std::isfinite(motion.fps))
    return make_error(ErrorCode::kInvalidArgument, "optimal_keyposes: the motion has no valid frame rate");
  if (options.count < 0 || !(options.budget_mm >= 0) || !std::isfinite(options.budget_mm) ||
      !(options.distance_s >= 0) || !std::isfinite(options.distance_s) || options.frames_per_beat < 1 ||
      options.max_gap_beats < 1)
    return make_error(ErrorCode::kInvalidArgument,
                      "optimal_keyposes: count, budget_mm and distance_s must be >= 0, frames_per_beat and "
                      "max_gap_beats >= 1");
  if (options.count == 0 && options.budget_mm == 0)
    return make_error(ErrorCode::kInvalidArgument,
                      "optimal_keyposes: give a keypose count or an error budget in mm");
  for (size_t j = 1; j < beats.times_s.size(); ++j)
    if (!(beats.times_s[j] >= beats.times_s[j - 1]))
      return make_error(ErrorCode::kInvalidArgument,
                        "optimal_keyposes: beat " + std::to_string(j) + " is earlier than the beat before");

  const int distance = static_cast<int>(std::lround(options.distance_s * motion.fps));
  const std::vector<Window> windows = beat_windows(n, motion.fps, beats.times_s, distance);
  const int beat_count = static_cast<int>(windows.size());
  if (beat_count == 0)
    return make_error(ErrorCode::kNotEnoughData, "optimal_keyposes: no beat falls inside the take");
  if (options.count > beat_count)
    return make_error(ErrorCode::kInvalidArgument,
                      "optimal_keyposes: " + std::to_string(options.count) + " keyposes asked, but only " +
                          std::to_string(beat_count) + " beats lie inside the take (one keypose per beat)");

  // As many frames per window as keep the table within kMaxSegments; with a count, stretches long enough to
  // cover the take in count + 1 steps.
  Nodes nodes;
  int span = 0;
  for (int per = options.frames_per_beat; per >= 1; --per) {
    nodes = dp_nodes(windows, n, per, options.candidate_frames);
    const int count = static_cast<int>(nodes.frame.size());
    span = std::max({options.max_gap_beats * per, 2 * per,
                     options.count > 0 ? 2 * ((count + options.count) / (options.count + 1)) : 0});
    span = std::min(span, count - 1);
    if (static_cast<double>(count) * span <= kMaxSegments) break;
  }

  const SegmentErrorTable table(p);
  Layers layers(nodes, segment_costs(table, nodes, span), span);
  const double per_rms = 1.0 / (static_cast<double>(n) * static_cast<double>(p.cols() / 3));
  auto rms_mm = [&](double squared) { return 1000 * std::sqrt(squared * per_rms); };
  if (options.count > 0) {
    while (layers.keyposes() < options.count) layers.add_layer();
  } else {
    double best = kInf;
    while (layers.keyposes() < beat_count) {
      layers.add_layer();
      best = std::min(best, layers.total());
      if (rms_mm(layers.total()) <= options.budget_mm) break;
    }
    if (!(rms_mm(layers.total()) <= options.budget_mm))
      return make_error(ErrorCode::kNotEnoughData,
                        "optimal_keyposes: no choice of keyposes near the beats rebuilds the motion within " +
                            mm(options.budget_mm) + " mm (best " + mm(rms_mm(best)) + " mm)");
  }
  if (!std::isfinite(layers.total()))
    return make_error(ErrorCode::kNotEnoughData, "optimal_keyposes: " + std::to_string(layers.keyposes()) +
                                                     " keyposes cannot be placed one per beat within " +
                                                     std::to_string(span) +
                                                     " candidate frames of each other");

  OptimalKeyposes out;
  std::vector<int> window_of;
  for (int node : layers.trace()) {
    out.frames.push_back(nodes.frame[static_cast<size_t>(node)]);
    window_of.push_back(nodes.window[static_cast<size_t>(node)]);
  }
  refine(table, windows, out.frames, window_of);
  double total = 0;
  int before = 0;
  for (size_t i = 0; i < out.frames.size(); ++i) {
    total += table.squared_error(before, out.frames[i]);
    before = out.frames[i];
    out.beats.push_back(windows[static_cast<size_t>(window_of[i])].beat);
  }
  total += table.squared_error(before, n - 1);
  out.rms_mm = rms_mm(total);
  return out;
}

}  // namespace keypose
