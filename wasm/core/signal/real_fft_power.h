// Power spectrum of real frames of one fixed power-of-two length, with the plan (twiddles, bit reversal) and
// the work buffers made once: the STFT calls it thousands of times per song.
#pragma once

#include <vector>

namespace keypose {

class RealFftPower {
 public:
  // size: a power of two >= 4 (is_supported); the caller keeps other sizes on a general FFT.
  explicit RealFftPower(int size);
  static bool is_supported(int size);

  // out[k] = |Σ_i frame[i] e^{−2πik/size}|² · scale for k = 0..size/2 (size/2 + 1 values).
  void power(const float* frame, float* out, float scale);

 private:
  int n_;                                   // real length
  int m_;                                   // complex length n_/2: two real samples packed into one complex
  std::vector<int> bitrev_;                 // m_ entries
  std::vector<float> stage_re_, stage_im_;  // per stage (len 8..m_), its len/2 twiddles one after another
  std::vector<float> post_re_, post_im_;    // e^{−2πik/n_} for the even/odd split, k = 0..m_
  std::vector<float> re_, im_;              // work buffers (split real/imaginary: stages vectorise)
};

}  // namespace keypose
