// Recognition of an incomplete person × task corpus (issue 25): the tensor's missing cells are completed by
// alternating least squares over the recorded ones (build_tensor_model → complete_tensor) instead of the
// corpus being refused. (1) The demo (Table 4.1's protocol: tensor from cycle 1, probes cycles 2-4) with a
// quarter of its 64 training cells removed at random (three seeds), against the complete tensor. (2) The
// real ChoreoNet corpus as it is: each take a "person", each figure a task, the first instance of a figure in
// a take trains, its later instances in the same take are the probes. Prints the accuracies; the pins assert
// what was measured when written, with a margin.
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "choreonet_clips_for_tests.h"
#include "core/style/assign_segment_roles.h"
#include "core/style/cut_style_segments.h"
#include "core/style/recognize_segments.h"
#include "core/synth/synth_options.h"
#include "style_demo_for_tests.h"

namespace keypose {
namespace {

const std::vector<StyleSegment>& demo_segments() {
  static const std::vector<StyleSegment> segments = [] {
    auto cut = cut_style_segments(testing::demo_style_takes());
    EXPECT_TRUE(cut.ok());
    return cut.ok() ? std::move(cut).value() : std::vector<StyleSegment>();
  }();
  return segments;
}

// Table 4.1's roles, then `remove` of the training cells chosen at random (SynthRandom, seeded) made
// neither train nor probe: the person never danced that task as far as the model knows.
Result<StyleRecognition> recognize_demo_without(int remove, std::uint64_t seed) {
  auto segments = assign_segment_roles(demo_segments(), {});
  if (!segments) return segments.error();
  std::vector<int> train;
  for (size_t i = 0; i < segments->size(); ++i)
    if ((*segments)[i].role == SegmentRole::kTrain) train.push_back(static_cast<int>(i));
  SynthRandom random(seed, 25);
  std::vector<StyleSegment> kept;
  std::set<int> dropped;
  while (static_cast<int>(dropped.size()) < remove)
    dropped.insert(train[random.below(static_cast<int>(train.size()))]);
  for (size_t i = 0; i < segments->size(); ++i)
    if (!dropped.count(static_cast<int>(i))) kept.push_back((*segments)[i]);
  return recognize_segments(std::move(kept));
}

TEST(RecognizeIncompleteTensor, DemoWithAQuarterOfTheCellsMissingPin) {
  auto complete = recognize_demo_without(0, 1);
  ASSERT_TRUE(complete.ok()) << complete.error().message;
  EXPECT_EQ(complete->filled_cells, 0);
  std::printf("Demo, Table 4.1 protocol: complete tensor: tasks %d/%d, people %d/%d\n",
              complete->task->correct, complete->task->probes, complete->person->correct,
              complete->person->probes);
  int task_correct = 0, person_correct = 0, probes = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    auto r = recognize_demo_without(16, seed);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->filled_cells, 16);
    EXPECT_EQ(r->task->probes, 192);  // the probes of cycles 2-4 are all there
    std::printf(
        "Demo, 16 of 64 cells removed (seed %d): tasks %d/%d, people %d/%d (nearest neighbour %d, %d)\n",
        static_cast<int>(seed), r->task->correct, r->task->probes, r->person->correct, r->person->probes,
        r->task->nearest_neighbour_correct, r->person->nearest_neighbour_correct);
    EXPECT_GT(r->person->correct, r->person->nearest_neighbour_correct);
    task_correct += r->task->correct;
    person_correct += r->person->correct;
    probes += r->task->probes;
  }
  std::printf("Demo, 16 of 64 cells removed, three seeds: tasks %.1f %%, people %.1f %%\n",
              100.0 * task_correct / probes, 100.0 * person_correct / probes);
  // Measured when written: complete 192/192 tasks, 171/192 people; 16 cells removed, seeds 1-3: tasks
  // 192/192 each, people 159, 162, 158 of 192 (83.2 %; nearest neighbour 124, 115, 119).
  EXPECT_GE(static_cast<double>(task_correct) / probes, 0.95);
  EXPECT_GE(static_cast<double>(person_correct) / probes, 0.78);
}

TEST(RecognizeIncompleteTensor, ChoreoNetCorpusAsItIsPin) {
  KEYPOSE_REQUIRE_FILE(csv, "choreonet/movement_interval.csv");
  std::vector<testing::ChoreoNetClip> clips = testing::choreonet_clips(csv);
  std::stable_sort(clips.begin(), clips.end(),
                   [](const auto& a, const auto& b) { return a.instance < b.instance; });
  std::set<std::pair<std::string, std::string>> taken;
  std::vector<StyleSegment> segments;
  for (const testing::ChoreoNetClip& c : clips) {
    auto v = style_vector(testing::choreonet_motion(c.file), c.start, c.end);
    ASSERT_TRUE(v.ok()) << c.file << " " << v.error().message;
    StyleSegment s;
    s.range.start_frame = c.start;
    s.range.end_frame = c.end;
    s.task = c.figure;
    s.person = c.file;
    s.role = taken.insert({c.file, c.figure}).second ? SegmentRole::kTrain : SegmentRole::kProbe;
    s.vector = std::move(v).value();
    segments.push_back(std::move(s));
  }
  auto r = recognize_segments(segments);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const size_t cells = r->model.people.size() * r->model.tasks.size();
  std::printf(
      "ChoreoNet as it is: %zu takes x %zu figures, %zu cells recorded, %d filled; %d probes: task %d "
      "(%.1f %%, nearest neighbour %d), take %d (%.1f %%, nearest neighbour %d)\n",
      r->model.people.size(), r->model.tasks.size(), cells - r->filled_cells, r->filled_cells,
      r->task->probes, r->task->correct, 100 * r->task->accuracy().value_or(0),
      r->task->nearest_neighbour_correct, r->person->correct, 100 * r->person->accuracy().value_or(0),
      r->person->nearest_neighbour_correct);
  // Measured when written: 13 takes x 66 figures, 92 cells recorded, 766 filled; 20 probes: task 18 (90 %,
  // nearest neighbour 16), take 8 (40 %, nearest neighbour 14: the completed cells outnumber the recorded
  // ones eight to one and blur the takes apart).
  EXPECT_EQ(r->filled_cells, 766);
  EXPECT_EQ(r->task->probes, 20);
  EXPECT_GE(r->task->accuracy().value_or(0), 0.8);
}

}  // namespace
}  // namespace keypose
