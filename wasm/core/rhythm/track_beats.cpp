#include "core/rhythm/track_beats.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace keypose {
namespace {

// Removes the moving mean (centred window) and half-wave rectifies, then scales to unit standard deviation:
// what remains are the rises that stand out of their surroundings, comparable across songs.
std::vector<double> normalise_curve(const std::vector<double>& curve, int half_window) {
  const int n = static_cast<int>(curve.size());
  std::vector<double> prefix(n + 1, 0.0);
  for (int i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + curve[i];
  std::vector<double> out(n);
  for (int i = 0; i < n; ++i) {
    const int a = std::max(0, i - half_window), b = std::min(n, i + half_window + 1);
    out[i] = std::max(0.0, curve[i] - (prefix[b] - prefix[a]) / (b - a));
  }
  double sq = 0;
  for (double v : out) sq += v * v;
  const double rms = std::sqrt(sq / std::max(1, n));
  if (rms > 0)
    for (double& v : out) v /= rms;
  return out;
}

std::vector<double> gaussian_blur(const std::vector<double>& x, double sigma) {
  if (sigma < 0.5) return x;
  const int radius = static_cast<int>(std::ceil(3 * sigma));
  std::vector<double> kernel(2 * radius + 1);
  for (int k = -radius; k <= radius; ++k) kernel[k + radius] = std::exp(-0.5 * k * k / (sigma * sigma));
  const int n = static_cast<int>(x.size());
  std::vector<double> out(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double acc = 0;
    for (int k = -radius; k <= radius; ++k) {
      const int j = i + k;
      if (j >= 0 && j < n) acc += kernel[k + radius] * x[j];
    }
    out[i] = acc;
  }
  return out;
}

// Ellis 2007: cumulative score C(t) = s(t) + max_p [C(p) − α log²((t − p)/τ)], p in [t − 2τ, t − τ/2].
// The search window, the default tightness 100 and the 1 % start gate below follow librosa's beat_track
// (librosa.beat.__beat_track_dp), which implements Ellis' paper; the last-beat rule does not (see there).
std::vector<int> dynamic_programming_beats(const std::vector<double>& local, double period,
                                           double tightness) {
  const int n = static_cast<int>(local.size());
  const int min_step = std::max(1, static_cast<int>(std::round(period / 2)));
  const int max_step = std::max(min_step, static_cast<int>(std::round(period * 2)));
  std::vector<double> penalty(max_step + 1, 0.0);
  for (int d = min_step; d <= max_step; ++d) {
    const double l = std::log(d / period);
    penalty[d] = tightness * l * l;
  }
  std::vector<double> cumulative(n);
  std::vector<int> back(n, -1);
  const double max_local = *std::max_element(local.begin(), local.end());
  bool started = false;  // before the first real onset, chains are not started (no beats in leading silence)
  for (int t = 0; t < n; ++t) {
    double best = -1e300;
    int arg = -1;
    for (int d = min_step; d <= max_step && t - d >= 0; ++d) {
      const double v = cumulative[t - d] - penalty[d];
      if (v > best) {
        best = v;
        arg = t - d;
      }
    }
    if (started && arg >= 0) {
      cumulative[t] = local[t] + best;
      back[t] = arg;
    } else {
      cumulative[t] = local[t];
    }
    if (!started && local[t] > 0.01 * max_local) started = true;
  }
  // The last beat: the best end among the last max_step frames, which every chain could have reached (as in
  // track_beats_varying_tempo). librosa's rule, the latest local maximum of C above half the median maximum,
  // took a weak bump just after the true last beat: C grows along the song, so late maxima always pass.
  const int tail = std::max(0, n - 1 - max_step);
  const int last =
      static_cast<int>(std::max_element(cumulative.begin() + tail, cumulative.end()) - cumulative.begin());
  std::vector<int> beats;
  for (int t = last; t >= 0; t = back[t]) beats.push_back(t);
  std::reverse(beats.begin(), beats.end());
  return beats;
}

double interp(const std::vector<double>& x, double pos) {
  const int n = static_cast<int>(x.size());
  if (pos <= 0) return x.front();
  if (pos >= n - 1) return x.back();
  const int i = static_cast<int>(pos);
  return x[i] + (pos - i) * (x[i + 1] - x[i]);
}

// The dissertation: pulse-train phase, then each beat at the local maximum near previous beat + period.
std::vector<int> pulse_train_beats(const std::vector<double>& local, double period, double share) {
  const int n = static_cast<int>(local.size());
  double best = -1, phase = 0;
  for (int p = 0; p < static_cast<int>(std::ceil(period)); ++p) {
    double s = 0;
    for (double t = p; t < n; t += period) s += interp(local, t);
    if (s > best) {
      best = s;
      phase = p;
    }
  }
  const int radius = std::max(1, static_cast<int>(std::round(share * period)));
  std::vector<int> beats;
  double predicted = phase;
  while (predicted < n) {
    const int c = static_cast<int>(std::round(predicted));
    int arg = std::clamp(c, 0, n - 1);
    for (int t = std::max(0, c - radius); t <= std::min(n - 1, c + radius); ++t)
      if (local[t] > local[arg]) arg = t;
    beats.push_back(arg);
    predicted = arg + period;
  }
  return beats;
}

// Onset strength under each beat, averaged with its neighbours (weights ½, 1, ½): the weak beats of a bar
// borrow from the strong ones, so that a waltz's second and third beats are not taken for noise.
std::vector<double> beat_strength(const std::vector<int>& beats, const std::vector<double>& local) {
  const size_t n = beats.size();
  std::vector<double> out(n);
  for (size_t i = 0; i < n; ++i) {
    double sum = local[beats[i]], weight = 1;
    if (i > 0) sum += 0.5 * local[beats[i - 1]], weight += 0.5;
    if (i + 1 < n) sum += 0.5 * local[beats[i + 1]], weight += 0.5;
    out[i] = sum / weight;
  }
  return out;
}

// Drops leading and trailing beats that sit on nothing (silence before and after the music), as librosa's
// __trim_beats does (it thresholds at half the RMS of the smoothed beat scores). The onset
// under the beat itself decides: a neighbour's strength must not keep a beat in silence. The threshold,
// 7.5 % of the beats' RMS onset, keeps a fade-out's beats: measured 0.15 dropped the Ballroom waltz's last
// two annotated beats (F 0.971 -> 1.000 at 0.05-0.10; the other files unchanged).
void trim_weak_ends(std::vector<int>& beats, const std::vector<double>& local) {
  if (beats.size() < 3) return;
  double sq = 0;
  for (int b : beats) sq += local[b] * local[b];
  const double threshold = 0.075 * std::sqrt(sq / beats.size());
  size_t first = 0, last = beats.size();
  while (first < last && local[beats[first]] < threshold) ++first;
  while (last > first && local[beats[last - 1]] < threshold) --last;
  beats = std::vector<int>(beats.begin() + first, beats.begin() + last);
}

double window_max(const std::vector<double>& x, double centre, int radius) {
  const int n = static_cast<int>(x.size());
  const int c = static_cast<int>(std::round(centre));
  double best = 0;
  for (int t = std::max(0, c - radius); t <= std::min(n - 1, c + radius); ++t) best = std::max(best, x[t]);
  return best;
}

// Moves the grid onto the midpoints between beats when the bass onsets sit there (see offbeat_margin).
void lock_to_bass(std::vector<int>& beats, const std::vector<double>& low, double period, double margin) {
  if (beats.size() < 4 || margin <= 0) return;
  const int radius = std::max(1, static_cast<int>(std::round(period / 16)));
  double on = 0, off = 0;
  for (size_t i = 0; i + 1 < beats.size(); ++i) {
    on += window_max(low, beats[i], radius);
    off += window_max(low, 0.5 * (beats[i] + beats[i + 1]), radius);
  }
  if (!(off > margin * on)) return;
  // Each new beat sits on the strongest bass onset near the midpoint.
  const int search = std::max(1, static_cast<int>(std::round(period / 8)));
  const int n = static_cast<int>(low.size());
  std::vector<int> moved;
  for (size_t i = 0; i + 1 < beats.size(); ++i) {
    const int c = (beats[i] + beats[i + 1]) / 2;
    int arg = c;
    for (int t = std::max(0, c - search); t <= std::min(n - 1, c + search); ++t)
      if (low[t] > low[arg]) arg = t;
    if (moved.empty() || arg > moved.back()) moved.push_back(arg);
  }
  beats = std::move(moved);
}

// start_s: the time of the curve's frame 0 (OnsetCurve::start_s); frame t is at start_s + t / curve_rate.
Result<BeatGrid> track(const std::vector<double>& curve, const std::vector<double>* low_band,
                       double curve_rate, double start_s, const BeatTrackOptions& options) {
  if (!(curve_rate > 0))
    return make_error(ErrorCode::kInvalidArgument,
                      "track_beats: curve rate must be positive (got " + std::to_string(curve_rate) + ")");
  if (!(options.tightness >= 0) || !(options.refine_share >= 0 && options.refine_share < 0.5) ||
      !(options.pulse_search_share > 0 && options.pulse_search_share < 0.5) || !(options.detrend_s >= 0))
    return make_error(
        ErrorCode::kInvalidArgument,
        "track_beats: need tightness >= 0, 0 <= refine_share < 0.5, 0 < pulse_search_share < 0.5, "
        "detrend_s >= 0");
  const VaryingTempoOptions& v = options.varying;
  if (!(v.range_octaves > 0 && v.range_octaves <= 3) || v.steps_per_octave < 1 || v.steps_per_octave > 256 ||
      !(v.max_change > 0) || !(v.level_jump_window >= 0) || !(v.change_weight >= 0) ||
      !(v.tempo_weight >= 0) || !(v.beat_cost >= 0) || std::isnan(v.level_jump_cost))
    return make_error(
        ErrorCode::kInvalidArgument,
        "track_beats: varying tempo needs 0 < range_octaves <= 3, 1 <= steps_per_octave <= 256, "
        "max_change > 0 and non-negative weights");
  const TempoSteadinessOptions& st = options.steadiness;
  if (!(st.window_s > 0) || !(st.hop_s > 0) || !(st.tolerance >= 0 && st.tolerance < 0.5) ||
      !(st.min_share >= 0 && st.min_share <= 1))
    return make_error(ErrorCode::kInvalidArgument,
                      "track_beats: steadiness needs window_s > 0, hop_s > 0, 0 <= tolerance < 0.5, "
                      "0 <= min_share <= 1");
  if (curve.empty()) return make_error(ErrorCode::kEmptyInput, "track_beats: the onset curve is empty");
  for (size_t i = 0; i < curve.size(); ++i)
    if (!std::isfinite(curve[i]))
      return make_error(ErrorCode::kInvalidArgument,
                        "track_beats: the onset curve is not finite at frame " + std::to_string(i));

  const int half_window = std::max(1, static_cast<int>(std::round(0.5 * options.detrend_s * curve_rate)));
  const std::vector<double> onset = normalise_curve(curve, half_window);
  if (*std::max_element(onset.begin(), onset.end()) <= 0)
    return make_error(ErrorCode::kNotEnoughData, "track_beats: no onsets (the signal is silent or constant)");

  auto tempo = estimate_tempo(onset, curve_rate, options.tempo);
  if (!tempo) return tempo.error();
  const double period = tempo->period_frames;

  // A soft version of the curve: the DP rewards being near a peak, not only exactly on it. σ = period / 32 is
  // librosa's local score (__beat_local_score), as is the scaling to unit deviation in normalise_curve.
  const std::vector<double> local = gaussian_blur(onset, period / 32);
  const double shortest = 60 * curve_rate / options.tempo.max_bpm,
               longest = 60 * curve_rate / options.tempo.min_bpm;
  std::vector<int> frames;
  bool varying = options.tracker == BeatTracker::kVaryingTempo;
  if (options.tracker == BeatTracker::kPulseTrain) {
    frames = pulse_train_beats(local, period, options.pulse_search_share);
  } else if (options.tracker == BeatTracker::kDynamicProgramming) {
    frames = dynamic_programming_beats(local, period, options.tightness);
  } else if (options.tracker == BeatTracker::kVaryingTempo) {
    frames = track_beats_varying_tempo(local, period, options.varying, shortest, longest).frames;
  } else {
    const double steadiness =
        measure_tempo_steadiness(onset, curve_rate, tempo->bpm, options.tempo, options.steadiness);
    varying = steadiness < options.steadiness.min_share;
    frames = varying ? track_beats_varying_tempo(local, period, options.varying, shortest, longest).frames
                     : dynamic_programming_beats(local, period, options.tightness);
  }
  trim_weak_ends(frames, local);
  if (low_band && low_band->size() == curve.size())
    lock_to_bass(frames, *low_band, period, options.offbeat_margin);

  // Each beat moves to the local maximum of the curve near it (the method's refinement), with a parabola
  // through the peak for a sub-frame time.
  const int radius = static_cast<int>(std::round(options.refine_share * period));
  const int n = static_cast<int>(onset.size());
  BeatGrid grid;
  grid.source = options.source;
  const std::vector<double> smoothed = beat_strength(frames, local);
  std::vector<double> strength;
  for (size_t k = 0; k < frames.size(); ++k) {
    const int f = frames[k];
    int arg = f;
    for (int t = std::max(0, f - radius); t <= std::min(n - 1, f + radius); ++t)
      if (onset[t] > onset[arg]) arg = t;
    double pos = arg;
    if (arg > 0 && arg + 1 < n) {
      const double a = onset[arg - 1], b = onset[arg], c = onset[arg + 1];
      const double denom = a - 2 * b + c;
      if (denom < 0) pos += std::clamp(0.5 * (a - c) / denom, -0.5, 0.5);
    }
    const double time = pos / curve_rate + start_s + options.latency_s;
    if (!grid.times_s.empty() && time <= grid.times_s.back()) continue;
    grid.times_s.push_back(std::max(0.0, time));
    strength.push_back(smoothed[k]);
  }
  if (grid.times_s.empty()) return grid;

  // Confidence: how strong the onsets at and around the beat are against the song's typical beat, times how
  // well the interval to the neighbours fits the period.
  std::vector<double> sorted = strength;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = std::max(1e-9, sorted[sorted.size() / 2]);
  const double period_s = period / curve_rate;
  const size_t count = grid.times_s.size();
  grid.confidence.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const double s = 1 - std::exp(-1.5 * strength[i] / median);
    // The interval expected here: the song's period, or on a varying-tempo path the local one (the median of
    // the four intervals around the beat), so that a rubato's beats are not doubted for following it.
    double expected_s = period_s;
    if (varying) {
      std::vector<double> around;
      for (size_t k = i >= 2 ? i - 2 : 0; k <= i + 1 && k + 1 < count; ++k)
        around.push_back(grid.times_s[k + 1] - grid.times_s[k]);
      if (!around.empty()) {
        std::sort(around.begin(), around.end());
        expected_s = around[around.size() / 2];
      }
    }
    double fit = 0, fits = 0;
    for (size_t j : {i - 1, i + 1}) {
      if (j >= count) continue;  // wraps for i == 0
      const double l = std::log(std::abs(grid.times_s[j] - grid.times_s[i]) / expected_s) / 0.1;
      fit += std::exp(-0.5 * l * l);
      fits += 1;
    }
    grid.confidence[i] = std::clamp(s * (fits > 0 ? fit / fits : 0.5), 0.0, 1.0);
  }
  if (count >= 2) {
    std::vector<double> intervals(count - 1);
    for (size_t i = 0; i + 1 < count; ++i) intervals[i] = grid.times_s[i + 1] - grid.times_s[i];
    std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
    grid.tempo_bpm = 60.0 / intervals[intervals.size() / 2];
  } else {
    grid.tempo_bpm = tempo->bpm;
  }
  return grid;
}

}  // namespace

Result<BeatGrid> track_beats_in_curve(const std::vector<double>& curve, double curve_rate,
                                      const BeatTrackOptions& options) {
  return track(curve, nullptr, curve_rate, 0, options);
}

Result<BeatGrid> track_beats(const AudioSignal& audio, const BeatTrackOptions& options) {
  if (audio.samples.empty())
    return make_error(ErrorCode::kEmptyInput, "track_beats: the audio has no samples");
  auto onset = onset_strength(audio, options.onset);
  if (!onset) return onset.error();
  return track_beats(*onset, options);
}

Result<BeatGrid> track_beats(const OnsetCurve& onset, const BeatTrackOptions& options) {
  return track(onset.values, &onset.low_band, onset.frame_rate, onset.start_s, options);
}

}  // namespace keypose
