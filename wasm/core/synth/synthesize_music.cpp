#include "core/synth/synthesize_music.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/synth/synth_options.h"

namespace keypose {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// Envelopes decay by a constant factor per sample and oscillators turn by a constant rotation per sample, and
// the pitched sounds (kick, bass and melody notes) are rendered once per distinct sound and then added where
// they sound: the demo is synthesised on the app's first load.
struct Mixer {
  std::vector<float>& out;  // mixed in place in the result (float is plenty for a sum of a few voices)
  double rate;
  std::vector<float> kick_sound;
  std::map<std::pair<double, int>, std::vector<float>> tone_sounds;  // by (frequency, kind)

  long start_of(double t) const { return std::lround(t * rate); }
  long length(long s0, double seconds) const {
    return std::max(0L, std::min(static_cast<long>(seconds * rate), static_cast<long>(out.size()) - s0));
  }
  double per_sample(double tau_s) const { return std::exp(-1.0 / (tau_s * rate)); }

  void add(double t, const std::vector<float>& sound, double gain) {
    const long s0 = start_of(t);
    const long n =
        std::max(0L, std::min(static_cast<long>(sound.size()), static_cast<long>(out.size()) - s0));
    const float g = static_cast<float>(gain);
    for (long i = 0; i < n; ++i) out[s0 + i] += g * sound[i];
  }

  // A kick: a sine gliding from ~150 Hz down to 50 Hz, 1 ms attack, a punchy first 15 ms over a longer body,
  // and a short click on top, so that the loudest moment is right at the beat.
  void kick(double t, double gain, SynthRandom& rng) {
    if (kick_sound.empty()) {
      const long n = static_cast<long>(0.35 * rate);
      const long attack_n = static_cast<long>(0.001 * rate);
      const long click_n = static_cast<long>(0.02 * rate);
      const double d_sweep = per_sample(0.03), d_punch = per_sample(0.015), d_body = per_sample(0.18),
                   d_click = per_sample(0.004);
      double sweep = 100, punch = 0.6, body = 0.4, click_env = 0.5, phase = 0, prev = 0;
      kick_sound.resize(n);
      for (long i = 0; i < n; ++i) {
        phase += kTwoPi * (50 + sweep) / rate;
        const double attack = i < attack_n ? static_cast<double>(i) / attack_n : 1.0;
        double v = (punch + body) * std::sin(phase);
        if (i < click_n) {
          const double x = rng.uniform(-1, 1);
          v += click_env * (x - prev);
          prev = x;
          click_env *= d_click;
        }
        kick_sound[i] = static_cast<float>(attack * v);
        sweep *= d_sweep;
        punch *= d_punch;
        body *= d_body;
      }
    }
    add(t, kick_sound, gain);
  }

  // Snare: a noise burst (new noise every hit) with a short 190 Hz tone underneath.
  void snare(double t, double gain, SynthRandom& rng) {
    const long s0 = start_of(t);
    const long n = length(s0, 0.25);
    const long attack_n = static_cast<long>(0.001 * rate);
    const double d_noise = per_sample(0.06), d_tone = per_sample(0.04);
    const double w = kTwoPi * 190 / rate, cr = std::cos(w), sr = std::sin(w);
    double noise = 1, tone = 0.6, c = 1, s = 0;
    for (long i = 0; i < n; ++i) {
      const double attack = i < attack_n ? static_cast<double>(i) / attack_n : 1.0;
      out[s0 + i] += static_cast<float>(gain * attack * (rng.uniform(-1, 1) * noise + tone * s));
      const double c2 = c * cr - s * sr;
      s = s * cr + c * sr;
      c = c2;
      noise *= d_noise;
      tone *= d_tone;
    }
  }

  // Hi-hat: differenced (high-passed) noise, very short.
  void hat(double t, double gain, SynthRandom& rng) {
    const long s0 = start_of(t);
    const long n = length(s0, 0.06);
    const double d = per_sample(0.015);
    double env = 0.5 * gain, prev = 0;
    for (long i = 0; i < n; ++i) {
      const double x = rng.uniform(-1, 1);
      out[s0 + i] += static_cast<float>(env * (x - prev));
      prev = x;
      env *= d;
    }
  }

  // A decaying tone of a few harmonics (plucked string / bass) at unit gain; harmonic h decays h times faster
  // than the fundamental and stops once inaudible. 3 ms attack; faded out over the last 20 ms to avoid a
  // click.
  std::vector<float> render_tone(double freq, double decay_s, double length_s, int harmonics) const {
    const long n = static_cast<long>(length_s * rate);
    const long attack_n = static_cast<long>(0.003 * rate);
    const long fade = std::min(n, static_cast<long>(0.02 * rate));
    std::vector<double> sound(n, 0.0);
    for (int h = 1; h <= harmonics; ++h) {
      const double f = freq * h;
      if (f > 0.45 * rate) break;
      const double w = kTwoPi * f / rate;
      const double cr = std::cos(w), sr = std::sin(w);
      const double amp = 1.0 / (h * h * 0.6 + 0.4);
      const double tau = decay_s / h;
      const long audible = std::min(n, static_cast<long>(tau * std::log(amp / 1e-4) * rate));
      const double step = per_sample(tau);
      double c = 1, s = 0, env = amp;
      for (long i = 0; i < audible; ++i) {
        sound[i] += env * s;
        const double c2 = c * cr - s * sr;
        s = s * cr + c * sr;
        c = c2;
        env *= step;
      }
    }
    for (long i = 0; i < std::min(n, attack_n); ++i) sound[i] *= static_cast<double>(i) / attack_n;
    for (long i = n - fade; i < n; ++i) sound[i] *= static_cast<double>(n - i) / fade;
    return std::vector<float>(sound.begin(), sound.end());
  }

  // kind 0: bass, 1: melody.
  void tone(double t, double freq, double gain, int kind) {
    auto it = tone_sounds.find({freq, kind});
    if (it == tone_sounds.end()) {
      std::vector<float> sound = kind == 0 ? render_tone(freq, 0.22, 0.5, 3) : render_tone(freq, 0.3, 0.9, 4);
      it = tone_sounds.emplace(std::make_pair(freq, kind), std::move(sound)).first;
    }
    add(t, it->second, gain);
  }
};

double note_hz(int semitones_from_a4) {
  return 440.0 * std::pow(2.0, semitones_from_a4 / 12.0);
}

}  // namespace

Result<AudioSignal> synthesize_music(const BeatGrid& beats, const MusicOptions& options) {
  const auto& times = beats.times_s;
  if (!(options.sample_rate >= 8000 && options.sample_rate <= 192000))
    return make_error(ErrorCode::kInvalidArgument, "synthesize_music: sample_rate " +
                                                       std::to_string(options.sample_rate) +
                                                       " Hz is outside 8000..192000");
  if (times.size() < 2)
    return make_error(ErrorCode::kNotEnoughData,
                      "synthesize_music: needs at least two beats, got " + std::to_string(times.size()));
  if (options.beats_per_bar < 1 || options.phrase_beats < 1)
    return make_error(ErrorCode::kInvalidArgument,
                      "synthesize_music: beats_per_bar and phrase_beats must be >= 1");
  for (size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i]) || times[i] < 0 || (i > 0 && times[i] <= times[i - 1]))
      return make_error(ErrorCode::kInvalidArgument,
                        "synthesize_music: beat " + std::to_string(i) + " at " + std::to_string(times[i]) +
                            " s is negative, not finite or not after the previous beat");
  }
  const double duration = options.duration_s > 0 ? options.duration_s : times.back() + 1.0;
  if (duration > options.max_duration_s)
    return make_error(ErrorCode::kTooLarge, "synthesize_music: " + std::to_string(duration) +
                                                " s of music exceeds the limit of " +
                                                std::to_string(options.max_duration_s) + " s");

  AudioSignal audio;
  audio.sample_rate = options.sample_rate;
  audio.samples.assign(static_cast<size_t>(std::ceil(duration * options.sample_rate)), 0.0f);
  Mixer mix{audio.samples, options.sample_rate, {}, {}};
  SynthRandom noise(options.seed, 1);
  SynthRandom melody_rng(options.seed, 2);

  // A phrase of eighth-note slots over the A minor pentatonic (the min'yo scale family of folk songs): mostly
  // steps, some rests, a note on every downbeat. Drawn once, repeated every phrase.
  const int scale[] = {-12, -9, -7, -5, -2, 0, 3, 5, 7, 10, 12};  // A3..A5 in semitones from A4
  const int scale_size = sizeof(scale) / sizeof(scale[0]);
  std::vector<int> phrase(2 * options.phrase_beats, -1);  // scale index or -1 for a rest
  int degree = 5;
  for (size_t slot = 0; slot < phrase.size(); ++slot) {
    const bool on_beat = slot % 2 == 0;
    if (!on_beat && melody_rng.uniform() < 0.45) continue;
    degree = std::clamp(degree + melody_rng.below(5) - 2, 3, scale_size - 1);
    phrase[slot] = degree;
  }
  // The last note of the phrase resolves to the tonic.
  phrase[phrase.size() - 2] = 5;
  phrase[phrase.size() - 1] = -1;

  // Bass roots per bar: A, D, E, A (semitones from A4), the root on each bar's first beat and the fifth on
  // its other strong beats; none on the weak ones, so that the bar can be heard (and counted) as real music's
  // is.
  const int bass_roots[] = {-36, -31, -29, -36};

  const int n = static_cast<int>(times.size());
  for (int b = 0; b < n; ++b) {
    const double t = times[b];
    const double next = b + 1 < n ? times[b + 1] : t + (times[b] - times[b - 1]);
    const double ibi = next - t;
    const int in_bar = b % options.beats_per_bar;
    const int bar = b / options.beats_per_bar;
    mix.kick(t, in_bar == 0 ? 1.0 : 0.85, noise);
    if (in_bar % 2 == 1) mix.snare(t, 0.32, noise);
    mix.hat(t, 0.22, noise);
    if (next < duration) mix.hat(t + ibi / 2, 0.14, noise);
    const int root = bass_roots[bar % 4];
    if (in_bar % 2 == 0) mix.tone(t, note_hz(in_bar == 0 ? root : root + 7), 0.32, 0);
    if (b >= options.melody_start_beat) {
      const int pb = (b - options.melody_start_beat) % options.phrase_beats;
      for (int half = 0; half < 2; ++half) {
        const int d = phrase[2 * pb + half];
        if (d < 0) continue;
        const double onset = t + half * ibi / 2;
        mix.tone(onset, note_hz(scale[d]), half == 0 ? 0.2 : 0.14, 1);
      }
    }
  }

  float peak = 0;
  for (float v : audio.samples) peak = std::max(peak, std::abs(v));
  if (peak > 0.9f) {
    const float gain = 0.9f / peak;
    for (float& v : audio.samples) v *= gain;
  }
  return audio;
}

}  // namespace keypose
