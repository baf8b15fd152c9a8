#include "cli/read_audio.h"

#include <vector>

#include <sndfile.h>

namespace keypose::cli {

Result<AudioSignal> read_audio(const std::string& path) {
  SF_INFO info{};
  SNDFILE* file = sf_open(path.c_str(), SFM_READ, &info);
  if (!file)
    return make_error(ErrorCode::kIoError, path + ": cannot read audio (" + sf_strerror(nullptr) + ")");
  if (info.channels < 1 || info.samplerate <= 0) {
    sf_close(file);
    return make_error(ErrorCode::kIoError, path + ": audio without channels or sample rate");
  }
  AudioSignal audio;
  audio.sample_rate = info.samplerate;
  if (info.frames > 0) audio.samples.reserve(static_cast<size_t>(info.frames));
  const int channels = info.channels;
  std::vector<float> block(4096 * static_cast<size_t>(channels));
  for (;;) {
    const sf_count_t got = sf_readf_float(file, block.data(), 4096);
    if (got <= 0) break;
    for (sf_count_t i = 0; i < got; ++i) {
      float sum = 0;
      for (int c = 0; c < channels; ++c) sum += block[i * channels + c];
      audio.samples.push_back(sum / channels);
    }
  }
  const int error = sf_error(file);
  const std::string message = sf_strerror(file);
  sf_close(file);
  if (error != SF_ERR_NO_ERROR)
    return make_error(ErrorCode::kIoError, path + ": decoding failed (" + message + ")");
  return audio;
}

}  // namespace keypose::cli
