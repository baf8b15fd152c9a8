// Task synthesis (issue 25) measured on the built-in demo, a bon-odori-like circle dance (an
// Aizu-bandaisan-like folk dance with its truth: the generator's own recordings): 8 performers × 8 tasks, the
// first cycle's segment of each cell (the ground-truth keyposes). Each cell hidden in turn is synthesised
// from the other 63 (leave_one_cell_out) and compared in mm with the hidden recording, next to the task mean
// of the other dancers and that mean plus the person's offset. Tests named
// ...Pin assert what was measured when written, with a margin; the others a relation.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/style/cut_style_segments.h"
#include "core/style/cut_task_cell.h"
#include "core/style/leave_one_cell_out.h"
#include "style_demo_for_tests.h"

namespace keypose {
namespace {

// One cell per (person, task): the segment of the given cycle.
std::vector<TaskCell> demo_cells(const SynthOptions& synth = {}, int cycle = 0) {
  const std::vector<StyleTake> takes = testing::demo_style_takes(synth);
  auto segments = cut_style_segments(takes);
  EXPECT_TRUE(segments.ok());
  std::vector<TaskCell> cells;
  if (!segments) return cells;
  for (const StyleSegment& s : *segments) {
    if (s.range.cycle != cycle) continue;
    auto cell =
        cut_task_cell(takes[s.take].positions, s.range.start_frame, s.range.end_frame, *s.person, s.task);
    EXPECT_TRUE(cell.ok());
    if (cell) cells.push_back(std::move(cell).value());
  }
  return cells;
}

LeaveOneOutSummary print_table(const char* title, const std::vector<LeaveOneOutCell>& cells) {
  std::printf("%s: person task frames (predicted) | synthesis | task mean | + offset  (mm)\n", title);
  for (const LeaveOneOutCell& c : cells)
    std::printf(
        "  %-4s %-4s %4d (%4d) | %7.1f | %7.1f | %7.1f%s\n", c.person.c_str(), c.task.c_str(), c.frames,
        c.predicted_frames, c.synthesis_mm, c.task_mean_mm, c.task_mean_plus_offset_mm,
        c.synthesis_mm < c.task_mean_mm && c.synthesis_mm < c.task_mean_plus_offset_mm ? "" : "  <- loses");
  const LeaveOneOutSummary s = summarize_leave_one_out(cells);
  std::printf(
      "%s: %d cells, mean synthesis %.1f mm, task mean %.1f mm, + offset %.1f mm; synthesis best on %d; "
      "%.2f ms per cell\n",
      title, s.cells, s.synthesis_mm, s.task_mean_mm, s.task_mean_plus_offset_mm, s.synthesis_beats_both,
      s.milliseconds);
  return s;
}

TEST(SynthesizeTaskOnDemo, LeaveOneCellOutErrorsPin) {
  const std::vector<TaskCell> cells = demo_cells();
  ASSERT_EQ(cells.size(), 64u);
  auto measured = leave_one_cell_out(cells);
  ASSERT_TRUE(measured.ok()) << measured.error().message;
  const LeaveOneOutSummary s = print_table("Demo leave one cell out", *measured);
  EXPECT_EQ(s.cells, 64);
  // Measured when written: synthesis 26.6 mm, task mean 45.9 mm, task mean + offset 30.9 mm; the synthesis
  // below both baselines on 55 of 64 cells.
  EXPECT_LT(s.synthesis_mm, 28.5);
  EXPECT_GT(s.task_mean_mm, 43.0);
}

TEST(SynthesizeTaskOnDemo, SynthesisBeatsBothBaselinesOnMostCells) {
  auto measured = leave_one_cell_out(demo_cells());
  ASSERT_TRUE(measured.ok());
  const LeaveOneOutSummary s = summarize_leave_one_out(*measured);
  EXPECT_GT(s.synthesis_beats_both, s.cells * 3 / 4) << s.synthesis_beats_both << " of " << s.cells;
  EXPECT_LT(s.synthesis_mm, s.task_mean_plus_offset_mm);
}

}  // namespace
}  // namespace keypose
