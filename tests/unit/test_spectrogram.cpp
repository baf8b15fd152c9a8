#include "core/signal/spectrogram.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/signal/resample.h"

namespace keypose {
namespace {

AudioSignal sine(double hz, double amplitude, double seconds, double rate) {
  AudioSignal a;
  a.sample_rate = rate;
  a.samples.resize(static_cast<size_t>(seconds * rate));
  for (size_t i = 0; i < a.samples.size(); ++i) a.samples[i] = amplitude * std::sin(2 * M_PI * hz * i / rate);
  return a;
}

TEST(Spectrogram, SineOnABinPeaksThereWithAQuarterOfItsSquaredAmplitude) {
  const double rate = 11025;
  const int window = 1024;
  const double hz = 93 * rate / window;  // exactly on bin 93
  const auto spec = spectrogram(sine(hz, 0.5, 2.0, rate), {window, 256});
  ASSERT_TRUE(spec.ok());
  EXPECT_EQ(spec->power.cols(), window / 2 + 1);
  EXPECT_EQ(spec->frame_count(), 1 + 22050 / 256);
  EXPECT_DOUBLE_EQ(spec->frame_rate, rate / 256);
  EXPECT_DOUBLE_EQ(spec->bin_hz, rate / window);
  const int mid = spec->frame_count() / 2;
  Eigen::Index peak;
  spec->power.row(mid).maxCoeff(&peak);
  EXPECT_EQ(peak, 93);
  EXPECT_NEAR(spec->power(mid, 93), 0.25 * 0.25, 1e-4);
  // Hann leakage: the neighbours get a quarter of the amplitude, two bins away nothing.
  EXPECT_NEAR(spec->power(mid, 94), 0.0625 / 4, 1e-4);
  EXPECT_LT(spec->power(mid, 96), 1e-8);
}

TEST(Spectrogram, FirstFrameIsCentredOnSampleZeroSoHalfTheWindowIsPadding) {
  const auto spec = spectrogram(sine(1000, 1.0, 1.0, 8000), {256, 64});
  ASSERT_TRUE(spec.ok());
  const int bin = static_cast<int>(std::round(1000 / spec->bin_hz));
  // Half of the window sees signal in frame 0: less power than in a full frame.
  EXPECT_LT(spec->power(0, bin), 0.8 * spec->power(10, bin));
  EXPECT_GT(spec->power(0, bin), 0.05 * spec->power(10, bin));
}

TEST(Spectrogram, RejectsEmptyAudioAndBadSizes) {
  AudioSignal empty;
  empty.sample_rate = 44100;
  EXPECT_EQ(spectrogram(empty).error().code, ErrorCode::kEmptyInput);
  const AudioSignal a = sine(440, 1, 0.1, 44100);
  EXPECT_EQ(spectrogram(a, {3, 1}).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(spectrogram(a, {512, 0}).error().code, ErrorCode::kInvalidArgument);
  AudioSignal no_rate = a;
  no_rate.sample_rate = 0;
  EXPECT_EQ(spectrogram(no_rate).error().code, ErrorCode::kInvalidArgument);
}

TEST(Resample, KeepsATonePassingBandAndRemovesOneAboveTheNewNyquist) {
  const double in_rate = 44100;
  for (double target : {11025.0, 16000.0}) {
    const auto low = resample(sine(440, 0.5, 1.0, in_rate), target);
    ASSERT_TRUE(low.ok());
    EXPECT_DOUBLE_EQ(low->sample_rate, target);
    EXPECT_NEAR(static_cast<double>(low->samples.size()), target, 1);
    double peak = 0;
    for (size_t i = low->samples.size() / 4; i < 3 * low->samples.size() / 4; ++i)
      peak = std::max(peak, std::abs(static_cast<double>(low->samples[i])));
    EXPECT_NEAR(peak, 0.5, 0.01) << target;
    // The tone at each sample time matches the original tone.
    const size_t i = low->samples.size() / 2;
    EXPECT_NEAR(low->samples[i], 0.5 * std::sin(2 * M_PI * 440 * i / target), 0.01) << target;

    const auto alias = resample(sine(0.6 * in_rate / 2, 0.5, 1.0, in_rate), target);  // 13.2 kHz
    ASSERT_TRUE(alias.ok());
    double rms = 0;
    for (float v : alias->samples) rms += v * v;
    EXPECT_LT(std::sqrt(rms / alias->samples.size()), 0.01) << target;
  }
}

TEST(Resample, RejectsBadRatesAndEmptyAudio) {
  EXPECT_EQ(resample(sine(440, 1, 0.1, 44100), 0).error().code, ErrorCode::kInvalidArgument);
  AudioSignal empty;
  empty.sample_rate = 44100;
  EXPECT_EQ(resample(empty, 11025).error().code, ErrorCode::kEmptyInput);
}

}  // namespace
}  // namespace keypose
