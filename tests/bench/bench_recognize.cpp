// The style experiment on the demo (8 performers × 8 tasks, 4 cycles) through the core's procedure: cutting
// the takes into style segments, and recognize_segments (the tensor of cycle 1, every segment recognised as a
// task and a person, known or alien) — the method needed 40-70 s per probe. ms_per_segment is the core's own
// mean time to recognise one segment in both modes.
#include <benchmark/benchmark.h>

#include "core/style/assign_segment_roles.h"
#include "core/style/cut_style_segments.h"
#include "core/style/recognize_segments.h"
#include "style_demo_for_tests.h"

namespace keypose {
namespace {

const std::vector<StyleTake>& demo_takes() {
  static const std::vector<StyleTake> takes = testing::demo_style_takes();
  return takes;
}

void BM_CutDemoTakes(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(cut_style_segments(demo_takes()));
}
BENCHMARK(BM_CutDemoTakes)->Unit(benchmark::kMillisecond);

// options.alien with performer 4 left out when `alien`, else Table 4.1's known recognition.
void recognize_demo(benchmark::State& state, bool alien) {
  StyleOptions options;
  options.alien = alien;
  if (alien) options.leave_out_person = testing::demo_person(3);
  const std::vector<StyleSegment> segments =
      std::move(assign_segment_roles(std::move(cut_style_segments(demo_takes())).value(), options)).value();
  double ms_per_segment = 0;
  for (auto _ : state) {
    auto r = recognize_segments(segments, options);
    ms_per_segment = r->recognition_ms;
    benchmark::DoNotOptimize(r);
  }
  state.counters["segments"] = static_cast<double>(segments.size());
  state.counters["ms_per_segment"] = ms_per_segment;
}

void BM_RecognizeDemoSegmentsKnown(benchmark::State& state) {
  recognize_demo(state, false);
}
BENCHMARK(BM_RecognizeDemoSegmentsKnown)->Unit(benchmark::kMillisecond);

void BM_RecognizeDemoSegmentsAlien(benchmark::State& state) {
  recognize_demo(state, true);
}
BENCHMARK(BM_RecognizeDemoSegmentsAlien)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace keypose

BENCHMARK_MAIN();
