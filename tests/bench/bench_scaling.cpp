// How the cost of the analysis grows (Google Benchmark, `npm run bench`): with the number of performers (the
// synthetic dance at 120 fps) and with the length of a take (a real 120 fps HDM05 take, its 41 labelled
// markers, tiled to 1, 5 and 30 minutes, with GTZAN country tiled as its music). Each analysis row is
// prepare_body_motion → extract_keyposes (compute_energy, candidates, selection) per performer plus
// track_beats of the music once; the per-stage CPU times and CPU ms per minute of motion are counters.
#include <benchmark/benchmark.h>

#include <cstring>
#include <ctime>

#include "core/body/prepare_body_motion.h"
#include "core/io/read_c3d.h"
#include "core/keypose/extract_keyposes.h"
#include "core/lowdim/compare_prototypes.h"
#include "core/lowdim/prepare_comparison.h"
#include "core/lowdim/rebuild_cycle.h"
#include "core/rhythm/track_beats.h"
#include "core/synth/synthesize_dance.h"
#include "support/test_data.h"
#include "wav_for_tests.h"

namespace keypose {
namespace {

constexpr const char* kRealTake = "hdm05-cmu/HDM_bd_05-01_01_120.c3d";
constexpr const char* kRealMusic = "beats/gtzan_country.00000.wav";

std::vector<std::uint8_t> data_bytes(const std::string& relative) {
  const std::string path = testing::data_path(relative);
  return path.empty() ? std::vector<std::uint8_t>{} : testing::read_bytes(path);
}

// The real take without its unlabelled points (HDM05 files hold 3 "*n" points besides the 41 markers).
Take labelled_markers(const Take& take) {
  std::vector<Eigen::Index> keep;
  for (int m = 0; m < take.marker_count(); ++m)
    if (take.labels[m].empty() || take.labels[m][0] != '*') keep.push_back(m);
  Take out = take;
  out.positions.resize(take.frame_count(), 3 * static_cast<Eigen::Index>(keep.size()));
  out.valid.resize(take.frame_count(), static_cast<Eigen::Index>(keep.size()));
  out.labels.clear();
  for (std::size_t k = 0; k < keep.size(); ++k) {
    out.positions.middleCols(3 * k, 3) = take.positions.middleCols(3 * keep[k], 3);
    out.valid.col(k) = take.valid.col(keep[k]);
    out.labels.push_back(take.labels[keep[k]]);
  }
  return out;
}

// frames frames of `take` played forwards, then backwards, and so on: no jump at the seams.
Take tiled_take(const Take& take, Eigen::Index frames) {
  Take out = take;
  out.positions.resize(frames, take.positions.cols());
  out.valid.resize(frames, take.valid.cols());
  const Eigen::Index n = take.frame_count();
  for (Eigen::Index f = 0; f < frames; ++f) {
    const Eigen::Index lap = f / n, at = f % n;
    const Eigen::Index source = lap % 2 == 0 ? at : n - 1 - at;
    out.positions.row(f) = take.positions.row(source);
    out.valid.row(f) = take.valid.row(source);
  }
  return out;
}

AudioSignal tiled_audio(const AudioSignal& audio, double seconds) {
  AudioSignal out;
  out.sample_rate = audio.sample_rate;
  out.samples.resize(static_cast<std::size_t>(seconds * audio.sample_rate));
  for (std::size_t i = 0; i < out.samples.size(); ++i)
    out.samples[i] = audio.samples[i % audio.samples.size()];
  return out;
}

// An Intel-float C3D of a take (mm, +Z up); frame counts over 65535 go to TRIAL:ACTUAL_START/END_FIELD.
std::vector<std::uint8_t> c3d_bytes(const Take& take) {
  const int markers = take.marker_count();
  const std::size_t frames = static_cast<std::size_t>(take.frame_count());
  std::vector<std::uint8_t> params;
  auto put = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    params.insert(params.end(), b, b + n);
  };
  auto put_i8 = [&](int v) { params.push_back(static_cast<std::uint8_t>(v)); };
  auto put_i16 = [&](int v) { put_i8(v & 0xff), put_i8((v >> 8) & 0xff); };
  auto entry = [&](int id, const std::string& name, int type, std::vector<int> dims,
                   const std::vector<std::uint8_t>& data) {
    put_i8(static_cast<int>(name.size()));
    put_i8(id);
    put(name.data(), name.size());
    put_i16(static_cast<int>(2 + 2 + dims.size() + data.size() + 1));  // offset to the next entry
    put_i8(type);
    put_i8(static_cast<int>(dims.size()));
    for (int d : dims) put_i8(d);
    put(data.data(), data.size());
    put_i8(0);  // no description
  };
  auto group = [&](int id, const std::string& name) {
    put_i8(static_cast<int>(name.size()));
    put_i8(-id);
    put(name.data(), name.size());
    put_i16(3);
    put_i8(0);
  };
  auto i16s = [](std::vector<int> v) {
    std::vector<std::uint8_t> out;
    for (int x : v) out.push_back(static_cast<std::uint8_t>(x & 0xff)), out.push_back((x >> 8) & 0xff);
    return out;
  };
  auto f32 = [](float v) {
    std::vector<std::uint8_t> out(4);
    std::memcpy(out.data(), &v, 4);
    return out;
  };
  const bool long_take = frames > 65535;
  std::vector<std::uint8_t> label_chars;
  for (const auto& l : take.labels) {
    std::string padded = l;
    padded.resize(16, ' ');
    label_chars.insert(label_chars.end(), padded.begin(), padded.end());
  }
  const std::size_t param_blocks = 4;  // enough for these few parameters
  const int data_block = static_cast<int>(2 + param_blocks);
  group(1, "POINT");
  entry(1, "USED", 2, {}, i16s({markers}));
  entry(1, "FRAMES", 2, {}, i16s({long_take ? 0xffff : static_cast<int>(frames)}));
  entry(1, "SCALE", 4, {}, f32(-1));
  entry(1, "RATE", 4, {}, f32(static_cast<float>(take.fps)));
  entry(1, "DATA_START", 2, {}, i16s({data_block}));
  entry(1, "UNITS", -1, {2}, {'m', 'm'});
  entry(1, "LABELS", -1, {16, markers}, label_chars);
  group(2, "TRIAL");
  entry(2, "ACTUAL_START_FIELD", 2, {2}, i16s({1, 0}));
  entry(2, "ACTUAL_END_FIELD", 2, {2},
        i16s({static_cast<int>(frames & 0xffff), static_cast<int>(frames >> 16)}));
  params.push_back(0), params.push_back(0);  // end of the chain

  std::vector<std::uint8_t> out((data_block - 1) * 512 + frames * markers * 16, 0);
  auto set_i16 = [&](std::size_t at, int v) { out[at] = v & 0xff, out[at + 1] = (v >> 8) & 0xff; };
  auto set_f32 = [&](std::size_t at, float v) { std::memcpy(&out[at], &v, 4); };
  out[0] = 2, out[1] = 0x50;
  set_i16(2, markers);
  set_i16(6, 1);
  set_i16(8, static_cast<int>(std::min<std::size_t>(frames, 65535)));
  set_f32(12, -1);
  set_i16(16, data_block);
  set_f32(20, static_cast<float>(take.fps));
  out[512] = 0, out[513] = 0x50, out[514] = static_cast<std::uint8_t>(param_blocks), out[515] = 84;
  std::memcpy(&out[516], params.data(), params.size());
  float* data = reinterpret_cast<float*>(&out[(data_block - 1) * 512]);
  for (std::size_t f = 0; f < frames; ++f)
    for (int m = 0; m < markers; ++m) {
      float* sample = data + (f * markers + m) * 4;
      for (int c = 0; c < 3; ++c) sample[c] = static_cast<float>(take.positions(f, 3 * m + c) * 1000.0);
      sample[3] = take.valid(f, m) ? 0.0f : -1.0f;
    }
  return out;
}

struct RealData {
  Take take;  // 41 markers, 120 fps
  AudioSignal music;
  bool ok() const { return take.frame_count() > 0 && !music.samples.empty(); }
};

const RealData& real_data() {
  static const RealData kData = [] {
    RealData d;
    const auto take_bytes = data_bytes(kRealTake);
    const auto music_bytes = data_bytes(kRealMusic);
    if (take_bytes.empty() || music_bytes.empty()) return d;
    auto take = read_c3d(take_bytes);
    if (take) d.take = labelled_markers(*take);
    d.music = testing::decode_wav_for_tests(music_bytes);
    return d;
  }();
  return kData;
}

// Process CPU seconds: this machine is shared, so the wall clock counts other people's work too (the
// benchmark's Time column is wall time, its CPU column the same measure as these counters).
double cpu_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}
double seconds_since(double start) {
  return cpu_seconds() - start;
}

// One scene's analysis: beats of the music once, then every performer's take prepared and its keyposes found.
void analyse(benchmark::State& state, const std::vector<Take>& takes, const AudioSignal& music) {
  double beats_s = 0, prepare_s = 0, keyposes_s = 0;
  std::size_t keyposes = 0;
  for (auto _ : state) {
    auto t0 = cpu_seconds();
    auto beats = track_beats(music);
    beats_s += seconds_since(t0);
    if (!beats) {
      state.SkipWithError(("track_beats: " + beats.error().message).c_str());
      return;
    }
    keyposes = 0;
    for (const Take& take : takes) {
      t0 = cpu_seconds();
      auto motion = prepare_body_motion(take);
      prepare_s += seconds_since(t0);
      if (!motion) {
        state.SkipWithError(("prepare_body_motion: " + motion.error().message).c_str());
        return;
      }
      t0 = cpu_seconds();
      auto extraction = extract_keyposes(*motion, *beats);
      keyposes_s += seconds_since(t0);
      if (!extraction) {
        state.SkipWithError(("extract_keyposes: " + extraction.error().message).c_str());
        return;
      }
      keyposes += extraction->keyposes.size();
    }
  }
  double motion_min = 0;
  for (const Take& take : takes) motion_min += take.duration_s() / 60.0;
  const double n = static_cast<double>(state.iterations());
  state.counters["beats_ms"] = 1e3 * beats_s / n;
  state.counters["prepare_ms"] = 1e3 * prepare_s / n;
  state.counters["keyposes_ms"] = 1e3 * keyposes_s / n;
  state.counters["motion_min"] = motion_min;
  state.counters["markers"] = takes.empty() ? 0 : takes[0].marker_count();
  state.counters["ms_per_motion_min"] = 1e3 * (beats_s + prepare_s + keyposes_s) / n / motion_min;
  state.counters["keyposes"] = static_cast<double>(keyposes);
}

// Arg: performers of the synthetic dance (4 cycles of 8 keyposes, about 45 s, 120 fps, 33 markers).
void BM_AnalysisPerPerformers(benchmark::State& state) {
  SynthOptions options;
  options.performers = static_cast<int>(state.range(0));
  options.fps = 120;
  auto dance = synthesize_dance(options);
  if (!dance) {
    state.SkipWithError(("synthesize_dance: " + dance.error().message).c_str());
    return;
  }
  analyse(state, dance->performers, dance->music);
}
BENCHMARK(BM_AnalysisPerPerformers)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Arg(16)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

// Arg: minutes of real 41-marker 120 fps motion (HDM05 tiled) with its music (GTZAN tiled); 3 minutes is the
// issue's browser target (read, beats, energy, candidates and keyposes under 300 ms).
void BM_AnalysisPerMinutes(benchmark::State& state) {
  const RealData& d = real_data();
  if (!d.ok()) {
    state.SkipWithError((std::string("test data absent: ") + kRealTake + " or " + kRealMusic).c_str());
    return;
  }
  const double seconds = 60.0 * static_cast<double>(state.range(0));
  const std::vector<Take> takes{tiled_take(d.take, static_cast<Eigen::Index>(seconds * d.take.fps))};
  analyse(state, takes, tiled_audio(d.music, seconds));
}
BENCHMARK(BM_AnalysisPerMinutes)->Arg(1)->Arg(3)->Arg(5)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnalysisPerMinutes)->Arg(30)->Iterations(1)->Unit(benchmark::kMillisecond);

// Arg: minutes of the same tiled motion written as an Intel-float C3D, then read.
void BM_ReadC3dPerMinutes(benchmark::State& state) {
  const RealData& d = real_data();
  if (!d.ok()) {
    state.SkipWithError((std::string("test data absent: ") + kRealTake + " or " + kRealMusic).c_str());
    return;
  }
  const auto frames = static_cast<Eigen::Index>(60.0 * static_cast<double>(state.range(0)) * d.take.fps);
  const std::vector<std::uint8_t> bytes = c3d_bytes(tiled_take(d.take, frames));
  Eigen::Index read_frames = 0;
  double read_s = 0;
  for (auto _ : state) {
    const auto t0 = cpu_seconds();
    auto take = read_c3d(bytes);
    read_s += seconds_since(t0);
    if (!take) {
      state.SkipWithError(("read_c3d: " + take.error().message).c_str());
      return;
    }
    read_frames = take->frame_count();
  }
  const double minutes = static_cast<double>(read_frames) / d.take.fps / 60.0;
  state.counters["motion_min"] = minutes;
  state.counters["ms_per_motion_min"] = 1e3 * read_s / static_cast<double>(state.iterations()) / minutes;
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
}
BENCHMARK(BM_ReadC3dPerMinutes)->Arg(1)->Arg(5)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadC3dPerMinutes)->Arg(30)->Iterations(1)->Unit(benchmark::kMillisecond);

// The demo's 8 performers as LowDimTakes at `fps` (empty and an error set on `state` when it fails).
std::vector<LowDimTake> demo_low_dim_takes(benchmark::State& state, double fps) {
  SynthOptions options;
  options.music = false;
  options.fps = fps;
  auto dance = synthesize_dance(options);
  if (!dance) {
    state.SkipWithError(("synthesize_dance: " + dance.error().message).c_str());
    return {};
  }
  std::vector<LowDimTake> takes;
  for (std::size_t p = 0; p < dance->performers.size(); ++p) {
    auto motion = prepare_body_motion(dance->performers[p]);
    if (!motion) {
      state.SkipWithError(("prepare_body_motion: " + motion.error().message).c_str());
      return {};
    }
    takes.push_back({dance->performers[p].subject,
                     motion->positions.cast<double>(),
                     dance->truth.performers[p].keypose_frames,
                     {}});
  }
  return takes;
}

// What the Eigen motion view asks of the core for the demo's 8 performers (Arg: frame rate): the prototypes
// (prepare_comparison) and the shown performer's cycle rebuilt with K' = 1..6 (rebuild_cycle).
void BM_EigenMotionViewOf8Performers(benchmark::State& state) {
  const std::vector<LowDimTake> takes = demo_low_dim_takes(state, static_cast<double>(state.range(0)));
  if (takes.empty()) return;
  for (auto _ : state) {
    auto comparison = prepare_comparison(takes);
    if (!comparison) {
      state.SkipWithError(("prepare_comparison: " + comparison.error().message).c_str());
      return;
    }
    auto shown = rebuild_cycle(*comparison, 0, {1, 2, 3, 4, 5, 6});
    if (!shown) {
      state.SkipWithError(("rebuild_cycle: " + shown.error().message).c_str());
      return;
    }
    benchmark::DoNotOptimize(shown);
  }
}
BENCHMARK(BM_EigenMotionViewOf8Performers)->Arg(60)->Arg(120)->Unit(benchmark::kMillisecond);

// The low-dimensional model of the demo's 8 performers (Arg: frame rate): compare_prototypes builds the
// keypose and the uniform eigen prototypes and rebuilds every cycle with K' = 1..6 components of each.
void BM_ComparePrototypesOf8Performers(benchmark::State& state) {
  const std::vector<LowDimTake> takes = demo_low_dim_takes(state, static_cast<double>(state.range(0)));
  if (takes.empty()) return;
  for (auto _ : state) {
    auto comparison = compare_prototypes(takes);
    if (!comparison) {
      state.SkipWithError(("compare_prototypes: " + comparison.error().message).c_str());
      return;
    }
    benchmark::DoNotOptimize(comparison);
  }
}
BENCHMARK(BM_ComparePrototypesOf8Performers)->Arg(60)->Arg(120)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace keypose

BENCHMARK_MAIN();
