// Compressed audio (FLAC, MP3) for the real-data beat tests, decoded by libsndfile as the CLI does
// (cli/read_audio.cpp). The test support library does not link libsndfile, so it is opened at run time
// (dlopen: glibc has it in libc); a machine without libsndfile skips these tests, or fails them when data is
// required.
#pragma once

#include <dlfcn.h>
#include <sndfile.h>

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/types.h"
#include "support/test_data.h"

namespace keypose::testing {

struct SndfileApi {
  SNDFILE* (*open)(const char*, int, SF_INFO*) = nullptr;
  sf_count_t (*readf_float)(SNDFILE*, float*, sf_count_t) = nullptr;
  int (*close)(SNDFILE*) = nullptr;
  bool ok() const { return open && readf_float && close; }
};

inline const SndfileApi& sndfile_api() {
  static const SndfileApi api = [] {
    SndfileApi a;
    void* lib = dlopen("libsndfile.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!lib) return a;
    a.open = reinterpret_cast<decltype(a.open)>(dlsym(lib, "sf_open"));
    a.readf_float = reinterpret_cast<decltype(a.readf_float)>(dlsym(lib, "sf_readf_float"));
    a.close = reinterpret_cast<decltype(a.close)>(dlsym(lib, "sf_close"));
    return a;
  }();
  return api;
}

// Mono (channels averaged) at the file's rate, optionally only [start_s, start_s + length_s). Empty samples
// when the file cannot be decoded.
inline AudioSignal decode_with_sndfile(const std::string& path, double start_s = 0, double length_s = 0) {
  AudioSignal audio;
  const SndfileApi& sf = sndfile_api();
  if (!sf.ok()) return audio;
  SF_INFO info{};
  SNDFILE* file = sf.open(path.c_str(), SFM_READ, &info);
  if (!file) return audio;
  const int channels = std::max(1, info.channels);
  std::vector<float> block(4096 * static_cast<size_t>(channels));
  const auto first = static_cast<sf_count_t>(start_s * info.samplerate);
  const auto last = length_s > 0 ? first + static_cast<sf_count_t>(length_s * info.samplerate) : -1;
  sf_count_t at = 0, got;
  while ((got = sf.readf_float(file, block.data(), 4096)) > 0 && (last < 0 || at < last)) {
    for (sf_count_t i = 0; i < got; ++i, ++at) {
      if (at < first || (last >= 0 && at >= last)) continue;
      float sum = 0;
      for (int c = 0; c < channels; ++c) sum += block[i * channels + c];
      audio.samples.push_back(sum / channels);
    }
  }
  sf.close(file);
  audio.sample_rate = info.samplerate;
  return audio;
}

}  // namespace keypose::testing

// Skips (fails when data is required) when libsndfile cannot be loaded.
#define KEYPOSE_REQUIRE_SNDFILE()                                                                      \
  if (!::keypose::testing::sndfile_api().ok()) {                                                       \
    if (::keypose::testing::data_required()) FAIL() << "libsndfile.so.1 is needed (scripts/setup.sh)"; \
    GTEST_SKIP() << "libsndfile.so.1 is not installed: compressed audio cannot be decoded";            \
  }
