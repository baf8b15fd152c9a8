// The method's total onset component D(t) (dissertation §2.2.1, eq. 2.1-2.2, after Goto): how much spectral
// power rose above the previous frame, summed over frequency. The input to tempo estimation and beat
// tracking.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/signal/spectrogram.h"
#include "core/types.h"

namespace keypose {

struct OnsetStrengthOptions {
  // The audio is decimated towards this rate first, by the integer factor nearest to sample_rate / this
  // (0 keeps the input rate): beats live below a few kHz, and the STFT is then 4x cheaper for 44.1 kHz.
  // window_size and hop_size are in samples at the rate actually used.
  double analysis_rate_hz = 11025;
  int window_size = 512;  // STFT window at the analysis rate (46 ms at 11025 Hz)
  int hop_size = 128;     // 11.6 ms at 11025 Hz (86 frames/s; measured as accurate as 10 ms)
  double min_hz = 30;     // bins below (rumble) and above (hiss) do not contribute
  double max_hz = 5000;
  // p(t,f) = log(1 + log_gain · power) when > 0 (perceptual loudness: quiet instruments count too);
  // 0 uses raw power as the method's text does. A large gain makes it log power with a floor 1e-7 below
  // full scale: a rise counts by its ratio, whatever the instrument's level. Measured (mir_eval F, waltz /
  // GTZAN country / guitar 2/4 / guitar 3/4): 1e4 0.971 / 0.944 / 1 / 1; 1e5 GTZAN 0.917; 1e6 and up to 1e8
  // 0.971 / 0.958 / 1 / 1 (GTZAN CMLt 0.944 -> 0.972 from 1e7), all with the end trimming of then (0.15);
  // 100 and 0 lose GTZAN's tempo (168 BPM).
  double log_gain = 1e7;
  // The bass band (kick drum, bass notes) is also summed on its own: it tells the beat from the off-beat.
  double low_band_max_hz = 200;
  // How much earlier than the onset itself D(t) peaks: in log power the rise is steepest as the onset enters
  // the window's leading half, before it reaches the frame's centre. Measured with these defaults on onsets
  // of known time (clicks, kicks, tones, a 10 ms attack; background noise from -70 to -15 dB against them):
  // the beats came 5.1-13.1 ms early, median 10.4 ms (tests/unit/test_track_beats.cpp checks it). The curve
  // carries it as its time origin (OnsetCurve::start_s).
  double lead_s = 0.010;
};

struct OnsetCurve {
  std::vector<double> values;    // #frames, D(t) >= 0 over [min_hz, max_hz]
  std::vector<double> low_band;  // #frames, D(t) over [min_hz, low_band_max_hz]
  double frame_rate = 0;         // frames per second
  // Frame t stands for the time start_s + t / frame_rate seconds: every reader (track_beats, beat_accents,
  // the timeline's curve) takes the curve's times from here. onset_strength sets it to options.lead_s: D(t)
  // peaks that long before the onset that makes it, so frame t is labelled with the onset's time.
  double start_s = 0;
};

// D(t) = Σ_f d(t,f), d(t,f) = max(p(t,f), p(t+1,f)) − PrevPow if min(p(t,f), p(t+1,f)) ≥ PrevPow else 0,
// PrevPow = max(p(t−1,f), p(t−1,f−1), p(t−1,f+1)). Frames 0 and #frames−1 have D = 0 (no neighbours).
// `power` is #frames by #bins of already compressed power; bins [first_bin, last_bin] are summed.
std::vector<double> onset_component(const MatrixRXf& power, int first_bin, int last_bin);

// Resample, STFT, compress and onset_component. Errors from resampling/STFT are passed on.
Result<OnsetCurve> onset_strength(const AudioSignal& audio, const OnsetStrengthOptions& options = {});

}  // namespace keypose
