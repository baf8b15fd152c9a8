// The analysis of one person × task cell on the demo (8 performers × 8 tasks, the first cycle), as the Style
// view and synthesizeTask run it (analyze_task_cell: the cell hidden, the model completed by ALS over the
// other 63, the cell synthesised and measured against both baselines), against a peer in the same run: the
// recognition of the same corpus (recognize_segments, Table 4.1: the tensor of cycle 1, every segment of
// cycles 2-4 recognised in both modes). The target is under 50 ms per cell in the browser.
#include <benchmark/benchmark.h>

#include "core/style/analyze_task_cell.h"
#include "core/style/assign_segment_roles.h"
#include "core/style/cut_style_segments.h"
#include "core/style/cut_task_cell.h"
#include "core/style/recognize_segments.h"
#include "style_demo_for_tests.h"

namespace keypose {
namespace {

const std::vector<StyleTake>& demo_takes() {
  static const std::vector<StyleTake> takes = testing::demo_style_takes();
  return takes;
}

const std::vector<TaskCell>& demo_cells() {
  static const std::vector<TaskCell> cells = [] {
    std::vector<TaskCell> out;
    const std::vector<StyleSegment> segments = std::move(cut_style_segments(demo_takes())).value();
    for (const StyleSegment& s : segments)
      if (s.range.cycle == 0)
        out.push_back(*cut_task_cell(demo_takes()[s.take].positions, s.range.start_frame, s.range.end_frame,
                                     *s.person, s.task));
    return out;
  }();
  return cells;
}

void BM_AnalyzeOneDemoCell(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(analyze_task_cell(demo_cells(), "P3", "T5"));
  state.counters["cells"] = static_cast<double>(demo_cells().size());
}
BENCHMARK(BM_AnalyzeOneDemoCell)->Unit(benchmark::kMillisecond);

void BM_RecognizeDemoCorpus(benchmark::State& state) {
  const std::vector<StyleSegment> segments =
      std::move(assign_segment_roles(std::move(cut_style_segments(demo_takes())).value(), {})).value();
  for (auto _ : state) benchmark::DoNotOptimize(recognize_segments(segments));
  state.counters["segments"] = static_cast<double>(segments.size());
}
BENCHMARK(BM_RecognizeDemoCorpus)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace keypose

BENCHMARK_MAIN();
