// Task synthesis (issue 25) on real motion capture: the ChoreoNet ballroom figures. A "person" is a take (a
// C3D file: a recording session; the performers are not documented) and a task a figure ("T-3"); a cell is
// the figure's first instance in that take. Each dance (tango, cha-cha, rumba) is its own corpus, as
// incomplete as it comes (a take holds only some of its dance's figures). Every cell whose figure is in
// another take and whose take has another figure is hidden in turn and synthesised (leave_one_cell_out);
// the rumba has one take, so none of its cells can be. Prints the per-cell table and the means; the pin
// asserts what was measured when written, with a margin.
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "choreonet_clips_for_tests.h"
#include "core/style/cut_task_cell.h"
#include "core/style/leave_one_cell_out.h"

namespace keypose {
namespace {

TEST(SynthesizeTaskOnChoreoNet, LeaveOneCellOutErrorsPin) {
  KEYPOSE_REQUIRE_FILE(csv, "choreonet/movement_interval.csv");
  std::vector<testing::ChoreoNetClip> clips = testing::choreonet_clips(csv);
  std::stable_sort(clips.begin(), clips.end(),
                   [](const auto& a, const auto& b) { return a.instance < b.instance; });
  std::map<char, std::vector<TaskCell>> dances;
  std::set<std::pair<std::string, std::string>> taken;
  for (const testing::ChoreoNetClip& c : clips) {
    if (!taken.insert({c.file, c.figure}).second) continue;  // a later instance in the same take
    auto cell = cut_task_cell(testing::choreonet_motion(c.file), c.start, c.end, c.file, c.figure);
    ASSERT_TRUE(cell.ok()) << cell.error().message;
    dances[c.figure[0]].push_back(std::move(cell).value());
  }
  std::vector<LeaveOneOutCell> all;
  for (const auto& [dance, cells] : dances) {
    auto measured = leave_one_cell_out(cells);
    if (!measured) {
      std::printf("ChoreoNet %c: %zu cells, none measurable (%s)\n", dance, cells.size(),
                  measured.error().message.c_str());
      continue;
    }
    const LeaveOneOutSummary s = summarize_leave_one_out(*measured);
    std::printf(
        "ChoreoNet %c: %zu cells, %d measured: synthesis %.1f mm, task mean %.1f mm, + offset %.1f mm, "
        "synthesis best on %d\n",
        dance, cells.size(), s.cells, s.synthesis_mm, s.task_mean_mm, s.task_mean_plus_offset_mm,
        s.synthesis_beats_both);
    all.insert(all.end(), measured->begin(), measured->end());
  }
  std::printf(
      "ChoreoNet leave one cell out: take figure frames (predicted) | synthesis | task mean | + offset "
      "(mm)\n");
  for (const LeaveOneOutCell& c : all)
    std::printf(
        "  %-11s %-5s %4d (%4d) | %7.1f | %7.1f | %7.1f%s\n", c.person.c_str(), c.task.c_str(), c.frames,
        c.predicted_frames, c.synthesis_mm, c.task_mean_mm, c.task_mean_plus_offset_mm,
        c.synthesis_mm < c.task_mean_mm && c.synthesis_mm < c.task_mean_plus_offset_mm ? "" : "  <- loses");
  const LeaveOneOutSummary s = summarize_leave_one_out(all);
  std::printf(
      "ChoreoNet all: %d cells, synthesis %.1f mm, task mean %.1f mm, + offset %.1f mm, synthesis best on "
      "%d, "
      "%.2f ms per cell\n",
      s.cells, s.synthesis_mm, s.task_mean_mm, s.task_mean_plus_offset_mm, s.synthesis_beats_both,
      s.milliseconds);
  // Measured when written: 37 cells (tango 30, cha-cha 7): synthesis 118.0 mm, task mean 110.4 mm, task mean
  // + offset 110.2 mm; the synthesis below both baselines on 4 cells only. On these corpora (two takes share
  // most figures) the interaction has one other take to learn from and adds error: the additive baseline
  // wins.
  EXPECT_EQ(s.cells, 37);
  EXPECT_LT(s.synthesis_mm, 125.0);
  EXPECT_LT(s.task_mean_plus_offset_mm, 117.0);
}

}  // namespace
}  // namespace keypose
