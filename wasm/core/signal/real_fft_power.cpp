#include "core/signal/real_fft_power.h"

#include <cmath>

namespace keypose {
namespace {

// One group of radix-2 butterflies: contiguous and alias-free, so the compiler vectorises it.
void butterflies(float* __restrict a_re, float* __restrict a_im, float* __restrict b_re,
                 float* __restrict b_im, const float* __restrict w_re, const float* __restrict w_im,
                 int half) {
  for (int j = 0; j < half; ++j) {
    const float tr = b_re[j] * w_re[j] - b_im[j] * w_im[j];
    const float ti = b_re[j] * w_im[j] + b_im[j] * w_re[j];
    b_re[j] = a_re[j] - tr;
    b_im[j] = a_im[j] - ti;
    a_re[j] += tr;
    a_im[j] += ti;
  }
}

// Two consecutive radix-2 stages (len, then 2 · len; q = len / 2) over one group of 4q, kept in registers
// between the stages: half the loads and stores, and the same operations in the same order as two passes.
void butterflies_twice(float* __restrict a_re, float* __restrict a_im, float* __restrict b_re,
                       float* __restrict b_im, float* __restrict c_re, float* __restrict c_im,
                       float* __restrict d_re, float* __restrict d_im, const float* __restrict w1_re,
                       const float* __restrict w1_im, const float* __restrict w2_re,
                       const float* __restrict w2_im, int q) {
  for (int j = 0; j < q; ++j) {
    // Stage len: (a, b) and (c, d), twiddle w1[j].
    const float t_re = b_re[j] * w1_re[j] - b_im[j] * w1_im[j];
    const float t_im = b_re[j] * w1_im[j] + b_im[j] * w1_re[j];
    const float u_re = d_re[j] * w1_re[j] - d_im[j] * w1_im[j];
    const float u_im = d_re[j] * w1_im[j] + d_im[j] * w1_re[j];
    const float a1_re = a_re[j] + t_re, a1_im = a_im[j] + t_im, b1_re = a_re[j] - t_re,
                b1_im = a_im[j] - t_im;
    const float c1_re = c_re[j] + u_re, c1_im = c_im[j] + u_im, d1_re = c_re[j] - u_re,
                d1_im = c_im[j] - u_im;
    // Stage 2 · len: (a, c) with w2[j], (b, d) with w2[j + q].
    const float v_re = c1_re * w2_re[j] - c1_im * w2_im[j];
    const float v_im = c1_re * w2_im[j] + c1_im * w2_re[j];
    const float x_re = d1_re * w2_re[j + q] - d1_im * w2_im[j + q];
    const float x_im = d1_re * w2_im[j + q] + d1_im * w2_re[j + q];
    a_re[j] = a1_re + v_re, a_im[j] = a1_im + v_im, c_re[j] = a1_re - v_re, c_im[j] = a1_im - v_im;
    b_re[j] = b1_re + x_re, b_im[j] = b1_im + x_im, d_re[j] = b1_re - x_re, d_im[j] = b1_im - x_im;
  }
}

}  // namespace

bool RealFftPower::is_supported(int size) {
  return size >= 4 && (size & (size - 1)) == 0;
}

RealFftPower::RealFftPower(int size) : n_(size), m_(size / 2), bitrev_(m_), re_(m_), im_(m_) {
  int bits = 0;
  while ((1 << bits) < m_) ++bits;
  for (int i = 0; i < m_; ++i) {
    int r = 0;
    for (int b = 0; b < bits; ++b)
      if (i & (1 << b)) r |= 1 << (bits - 1 - b);
    bitrev_[i] = r;
  }
  for (int len = 8; len <= m_; len *= 2)
    for (int j = 0; j < len / 2; ++j) {
      stage_re_.push_back(static_cast<float>(std::cos(2 * M_PI * j / len)));
      stage_im_.push_back(static_cast<float>(-std::sin(2 * M_PI * j / len)));
    }
  for (int k = 0; k <= m_; ++k) {
    post_re_.push_back(static_cast<float>(std::cos(2 * M_PI * k / n_)));
    post_im_.push_back(static_cast<float>(-std::sin(2 * M_PI * k / n_)));
  }
}

void RealFftPower::power(const float* frame, float* out, float scale) {
  float* __restrict re = re_.data();
  float* __restrict im = im_.data();
  const int m = m_;
  // Even samples as the real part, odd as the imaginary: one complex FFT of half the length. The input is
  // read in bit-reversed order (the permutation is its own inverse) straight into the first two radix-2
  // stages, whose twiddles 1 and −i need no multiplications.
  if (m >= 4) {
    const int* rev = bitrev_.data();
    for (int g = 0; g < m; g += 4) {
      const float* x0 = frame + 2 * rev[g];
      const float* x1 = frame + 2 * rev[g + 1];
      const float* x2 = frame + 2 * rev[g + 2];
      const float* x3 = frame + 2 * rev[g + 3];
      const float ar = x0[0] + x1[0], ai = x0[1] + x1[1], br = x0[0] - x1[0], bi = x0[1] - x1[1];
      const float cr = x2[0] + x3[0], ci = x2[1] + x3[1], dr = x2[1] - x3[1], di = -(x2[0] - x3[0]);  // · −i
      re[g] = ar + cr, im[g] = ai + ci, re[g + 2] = ar - cr, im[g + 2] = ai - ci;
      re[g + 1] = br + dr, im[g + 1] = bi + di, re[g + 3] = br - dr, im[g + 3] = bi - di;
    }
  } else {  // m == 2
    const float ar = frame[0], ai = frame[1], br = frame[2], bi = frame[3];
    re[0] = ar + br, im[0] = ai + bi, re[1] = ar - br, im[1] = ai - bi;
  }
  // Later stages, twiddles read contiguously per stage.
  const float* tw_re = stage_re_.data();
  const float* tw_im = stage_im_.data();
  for (int len = 8; len <= m;) {
    const int half = len / 2;
    if (2 * len <= m) {
      for (int g = 0; g < m; g += 2 * len)
        butterflies_twice(re + g, im + g, re + g + half, im + g + half, re + g + len, im + g + len,
                          re + g + len + half, im + g + len + half, tw_re, tw_im, tw_re + half, tw_im + half,
                          half);
      tw_re += half + len;
      tw_im += half + len;
      len *= 4;
      continue;
    }
    for (int g = 0; g < m; g += len)
      butterflies(re + g, im + g, re + g + half, im + g + half, tw_re, tw_im, half);
    tw_re += half;
    tw_im += half;
    len *= 2;
  }
  // Unpack the real spectrum: X[k] = E[k] + e^{−2πik/n} O[k], E and O from Z[k] and conj(Z[m − k]). (One
  // bin per iteration: the compiler vectorises this loop, the reversed reads included.)
  float* __restrict dst = out;
  const float* __restrict post_re = post_re_.data();
  const float* __restrict post_im = post_im_.data();
  const float dc = re[0] + im[0], nyquist = re[0] - im[0];
  dst[0] = dc * dc * scale;
  dst[m] = nyquist * nyquist * scale;
  for (int k = 1; k < m; ++k) {
    const float zr = re[k], zi = im[k], cr = re[m - k], ci = -im[m - k];
    const float er = 0.5f * (zr + cr), ei = 0.5f * (zi + ci);
    const float odd_r = 0.5f * (zi - ci), odd_i = -0.5f * (zr - cr);
    const float wr = post_re[k], wi = post_im[k];
    const float xr = er + wr * odd_r - wi * odd_i;
    const float xi = ei + wr * odd_i + wi * odd_r;
    dst[k] = (xr * xr + xi * xi) * scale;
  }
}

}  // namespace keypose
