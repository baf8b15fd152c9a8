// Native benchmarks of the pipeline's stages on real data (Google Benchmark): `npm run bench`.
// Stages whose data is absent are skipped with the reason in the benchmark's label.
#include <benchmark/benchmark.h>

#include "core/body/prepare_body_motion.h"
#include "core/io/read_c3d.h"
#include "core/keypose/extract_keyposes.h"
#include "core/rhythm/track_beats.h"
#include "core/synth/synthesize_dance.h"
#include "support/test_data.h"
#include "wav_for_tests.h"

namespace keypose {
namespace {

std::vector<std::uint8_t> data_bytes(benchmark::State& state, const std::string& relative) {
  const std::string path = testing::data_path(relative);
  if (path.empty()) state.SkipWithError(("test data absent: " + relative).c_str());
  return path.empty() ? std::vector<std::uint8_t>{} : testing::read_bytes(path);
}

void BM_SynthesizeDemo(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(synthesize_dance({}));
}
BENCHMARK(BM_SynthesizeDemo)->Unit(benchmark::kMillisecond);

void BM_ReadC3d(benchmark::State& state) {
  const auto bytes = data_bytes(state, "choreonet/c3d/1.c3d");
  if (bytes.empty()) return;
  for (auto _ : state) benchmark::DoNotOptimize(read_c3d(bytes));
  state.SetBytesProcessed(state.iterations() * bytes.size());
}
BENCHMARK(BM_ReadC3d)->Unit(benchmark::kMillisecond);

void BM_TrackBeats30s(benchmark::State& state) {
  const auto bytes = data_bytes(state, "beats/gtzan_country.00000.wav");
  if (bytes.empty()) return;
  const AudioSignal audio = testing::decode_wav_for_tests(bytes);
  for (auto _ : state) benchmark::DoNotOptimize(track_beats(audio));
  state.counters["audio_s"] = audio.duration_s();
}
BENCHMARK(BM_TrackBeats30s)->Unit(benchmark::kMillisecond);

void BM_KeyposesOfAChoreoNetTake(benchmark::State& state) {
  const auto bytes = data_bytes(state, "choreonet/c3d/1.c3d");
  if (bytes.empty()) return;
  const auto take = read_c3d(bytes);
  const auto motion = prepare_body_motion(*take);
  BeatGrid beats;
  for (double t = 0.5; t < take->duration_s(); t += 0.5) beats.times_s.push_back(t);
  beats.confidence.assign(beats.times_s.size(), 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(extract_keyposes(*motion, beats));
  state.counters["motion_s"] = take->duration_s();
}
BENCHMARK(BM_KeyposesOfAChoreoNetTake)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace keypose

BENCHMARK_MAIN();
