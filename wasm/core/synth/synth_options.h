// Options of the built-in synthetic dance, and the small deterministic generator its seed drives.
#pragma once

#include <cstdint>

namespace keypose {

// The defaults are the demo the app shows on first load: 8 performers dancing 4 cycles of 8 keyposes, one
// keypose every second beat, to music whose tempo drifts from 100 to 104 BPM.
struct SynthOptions {
  int performers = 8;          // 1..32
  int cycles = 4;              // 1..64
  int keyposes_per_cycle = 8;  // 2..16 (more than 8 repeats the table mirrored left/right)
  int beats_per_keypose = 2;   // 1..8: keyposes on every n-th beat
  int lead_in_beats = 4;       // beats before the first keypose (ready pose, then the move into keypose 1)
  int tail_beats = 4;          // beats after the last keypose (back to the ready pose)
  double start_bpm = 100;      // tempo of the first beat interval
  double end_bpm = 104;        // tempo of the last beat interval (linear in the beat index between)
  double first_beat_s = 0.5;   // time of beat 0
  double fps = 60;             // motion frame rate (1..1000; 120 is the Vicon setup of the method)
  double sample_rate = 44100;  // music sample rate (8000..192000)
  std::uint64_t seed = 1;
  double marker_noise_m = 0.001;       // standard deviation of the marker noise per coordinate, metres
  double max_timing_offset_s = 0.025;  // a performer's constant lead (<0) or lag (>0) is drawn within ±this
  double keypose_jitter_s = 0.005;  // plus a per-keypose jitter within ±this (the sum stays within ±30 ms)
  double floor_radius_m = 2.5;      // performers travel counter-clockwise around a circle of this radius
  bool music = true;                // false: no audio (beats and motion only)
};

// splitmix64-seeded xoshiro256**: the same numbers natively and in wasm (std:: distributions differ between
// standard libraries, so none is used). `stream` separates independent uses of one seed.
class SynthRandom {
 public:
  explicit SynthRandom(std::uint64_t seed, std::uint64_t stream = 0) {
    std::uint64_t x = seed ^ (0x9E3779B97F4A7C15ull * (stream + 1));
    for (auto& s : state_) s = splitmix64(x);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n).
  int below(int n) { return static_cast<int>(uniform() * n); }
  // Approximately standard normal: the sum of four uniforms (16 bits each, from one draw), centred and scaled
  // to unit variance (bounded at ±3.46). No libm call, so the values are bit-identical on every platform, and
  // cheap enough for marker noise.
  double normal() {
    const std::uint64_t r = next();
    const double sum =
        static_cast<double>((r & 0xFFFF) + ((r >> 16) & 0xFFFF) + ((r >> 32) & 0xFFFF) + (r >> 48));
    return (sum + 2.0) / 65536.0 * 1.7320508075688772 - 2.0 * 1.7320508075688772;
  }

 private:
  static std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

}  // namespace keypose
