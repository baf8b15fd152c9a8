// The method's experiments (dissertation 4.5, Tables 4.1-4.3) on the built-in demo, run by the core's
// procedure (core/style: cut_style_segments, assign_segment_roles, recognize_segments): 8 performers with
// their own style, 4 cycles of 8 keyposes, segments from the ground-truth keyposes. Prints the tables. A test
// named
// ...Pin asserts the accuracies measured when it was written, less a margin; the others assert a relation.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/keypose/extract_keyposes.h"
#include "core/style/assign_segment_roles.h"
#include "core/style/cut_style_segments.h"
#include "core/style/recognize_segments.h"
#include "core/style/recognize_takes.h"
#include "style_demo_for_tests.h"

namespace keypose {
namespace {

const std::vector<StyleSegment>& demo_segments() {
  static const std::vector<StyleSegment> segments = [] {
    auto cut = cut_style_segments(testing::demo_style_takes());
    EXPECT_TRUE(cut.ok()) << cut.error().message;
    return cut.ok() ? std::move(cut).value() : std::vector<StyleSegment>();
  }();
  return segments;
}

Result<StyleRecognition> recognize_demo(const StyleOptions& options) {
  auto segments = assign_segment_roles(demo_segments(), options);
  if (!segments) return segments.error();
  return recognize_segments(std::move(segments).value(), options);
}

struct Tally {
  int probes = 0;
  int correct = 0;
  double accuracy() const { return probes ? static_cast<double>(correct) / probes : 0; }
  void add(bool ok) {
    ++probes;
    correct += ok ? 1 : 0;
  }
};

// The segments of one mode's result that `keep` selects, tallied by the core's verdict.
void tally(const StyleRecognition& r, const ModeRecognition& mode,
           const std::function<bool(const StyleSegment&)>& keep, Tally& out) {
  for (size_t i = 0; i < r.segments.size(); ++i)
    if (keep(r.segments[i])) out.add(mode.segments[i].correct.value_or(false));
}

void print_row(const char* category, const Tally& t) {
  std::printf("| %-34s | %5d | %5d | %6.2f %% |\n", category, t.probes, t.correct, 100 * t.accuracy());
}

// Table 4.1: the tensor from cycle 1, every segment of cycles 2-4 a probe (the core's default roles).
const StyleRecognition& table41() {
  static const StyleRecognition r = [] {
    auto recognized = recognize_demo({});
    EXPECT_TRUE(recognized.ok()) << recognized.error().message;
    return recognized.ok() ? std::move(recognized).value() : StyleRecognition();
  }();
  return r;
}

TEST(RecognizeOnDemo, KnownComponentsTable41Pin) {
  const StyleRecognition& r = table41();
  ASSERT_TRUE(r.task && r.person);
  const ModeRecognition &task = *r.task, &person = *r.person;
  std::printf("Table 4.1 (demo): train cycle 1, probe cycles 2-4 (probes, correct, accuracy)\n");
  std::printf("| Task recognition                   | %5d | %5d | %6.2f %% |\n", task.probes, task.correct,
              100 * task.accuracy().value_or(0));
  std::printf("| Person recognition                 | %5d | %5d | %6.2f %% |\n", person.probes,
              person.correct, 100 * person.accuracy().value_or(0));
  std::printf("| Task, nearest neighbour            | %5d | %5d | %6.2f %% |\n", task.probes,
              task.nearest_neighbour_correct, 100 * task.nearest_neighbour_accuracy().value_or(0));
  std::printf("| Person, nearest neighbour          | %5d | %5d | %6.2f %% |\n", person.probes,
              person.nearest_neighbour_correct, 100 * person.nearest_neighbour_accuracy().value_or(0));
  // Measured when written: 192/192 tasks, 171/192 people (89.1 %); nearest neighbour 192/192, 150/192.
  EXPECT_EQ(task.probes, 192);
  EXPECT_EQ(person.probes, 192);
  EXPECT_GE(task.accuracy().value_or(0), 0.97);
  EXPECT_GE(person.accuracy().value_or(0), 0.84);
}

TEST(RecognizeOnDemo, TensorRecognisesPeopleBetterThanTheNearestNeighbour) {
  const StyleRecognition& r = table41();
  ASSERT_TRUE(r.person);
  // Measured when written: 171 against 150 of 192.
  EXPECT_GT(r.person->correct, r.person->nearest_neighbour_correct);
}

// Tables 4.2 and 4.3: each performer and each task left out in turn; tensor cycle 1, F_k cycle 2, probes
// cycle 3 (the left-out one's and the known ones').
struct AlienTables {
  Tally new_person, new_task, known_person_kept, known_task_kept;
  Tally task_alien_person, task_known_person, task_alien_person_largest, task_known_person_largest;
};

const AlienTables& alien_tables() {
  static const AlienTables t = [] {
    AlienTables out;
    const auto in_cycle_3 = [](const StyleSegment& s) { return s.range.cycle == 2; };
    for (int left = 0; left < 8; ++left) {
      const std::string person = testing::demo_person(left), task = "T" + std::to_string(left + 1);
      const auto is_left = [&](const StyleSegment& s) { return in_cycle_3(s) && *s.person == person; };
      const auto is_known = [&](const StyleSegment& s) { return in_cycle_3(s) && *s.person != person; };
      // A new person: the core's default shares, 0.05 for the person (Table 4.2), 0.12 for the task (4.3).
      StyleOptions o;
      o.alien = true;
      o.validation_cycle = 1;
      o.leave_out_person = person;
      auto r = recognize_demo(o);
      EXPECT_TRUE(r.ok()) << r.error().message;
      if (!r) return out;
      tally(*r, *r->person, is_left, out.new_person);
      tally(*r, *r->person, is_known, out.known_person_kept);
      tally(*r, *r->task, is_left, out.task_alien_person);
      tally(*r, *r->task, is_known, out.task_known_person);
      o.trained_statistic = TrainedStatistic::kLargest;
      o.recognize_people = false;
      auto largest = recognize_demo(o);
      EXPECT_TRUE(largest.ok()) << largest.error().message;
      if (!largest) return out;
      tally(*largest, *largest->task, is_left, out.task_alien_person_largest);
      tally(*largest, *largest->task, is_known, out.task_known_person_largest);
      // A new task: Table 4.2's share 0.05.
      StyleOptions t;
      t.alien = true;
      t.validation_cycle = 1;
      t.leave_out_task = task;
      t.task_threshold_share = 0.05;
      t.recognize_people = false;
      auto new_task = recognize_demo(t);
      EXPECT_TRUE(new_task.ok()) << new_task.error().message;
      if (!new_task) return out;
      tally(
          *new_task, *new_task->task, [&](const StyleSegment& s) { return in_cycle_3(s) && s.task == task; },
          out.new_task);
      tally(
          *new_task, *new_task->task, [&](const StyleSegment& s) { return in_cycle_3(s) && s.task != task; },
          out.known_task_kept);
    }
    return out;
  }();
  return t;
}

TEST(RecognizeOnDemo, AlienComponentsTables42And43Pin) {
  const AlienTables& t = alien_tables();
  std::printf("Table 4.2 (demo): leave one out, train cycle 1, trained values cycle 2, probe cycle 3\n");
  print_row("New task recognition", t.new_task);
  print_row("New person recognition", t.new_person);
  print_row("(known task recognised, eps 0.05)", t.known_task_kept);
  print_row("(known person recognised, eps 0.05)", t.known_person_kept);
  std::printf("Table 4.3 (demo): task recognition, eps 0.12, trained value = mean (largest)\n");
  print_row("Task recognition of alien person", t.task_alien_person);
  print_row("Task recognition of known person", t.task_known_person);
  print_row("(alien person, largest)", t.task_alien_person_largest);
  print_row("(known person, largest)", t.task_known_person_largest);
  // Measured when written: new task 64/64, new person 48/64 (75 %), known tasks kept 364/448 (81.3 %),
  // known people kept 281/448 (62.7 %); Table 4.3 40/64 (62.5 %) and 383/448 (85.5 %) with the mean,
  // 55/64 (85.9 %) and 435/448 (97.1 %) with the largest trained value.
  EXPECT_EQ(t.new_task.probes, 64);
  EXPECT_EQ(t.known_person_kept.probes, 448);
  EXPECT_GE(t.new_task.accuracy(), 0.95);
  EXPECT_GE(t.new_person.accuracy(), 0.65);
  EXPECT_GE(t.known_task_kept.accuracy(), 0.75);
  EXPECT_GE(t.known_person_kept.accuracy(), 0.55);
  EXPECT_GE(t.task_alien_person.accuracy(), 0.5);
  EXPECT_GE(t.task_known_person.accuracy(), 0.8);
  EXPECT_GE(t.task_alien_person_largest.accuracy(), 0.78);
  EXPECT_GE(t.task_known_person_largest.accuracy(), 0.92);
}

TEST(RecognizeOnDemo, LargestTrainedValueRecognisesMoreTasksThanTheMean) {
  const AlienTables& t = alien_tables();
  // Measured when written: 55 against 40 of 64 (alien person), 435 against 383 of 448 (known person).
  EXPECT_GT(t.task_alien_person_largest.correct, t.task_alien_person.correct);
  EXPECT_GT(t.task_known_person_largest.correct, t.task_known_person.correct);
}

// The whole chain without the ground truth's keyposes: keyposes extracted from the motion and the beats
// (the take trimmed to the dance's first..last keypose), the cycle and the tasks found by segment_tasks, then
// Table 4.1's protocol (recognize_takes with its defaults). Tasks are numbered from each performer's first
// extracted keypose, so they agree between performers only when every extraction starts on the same keypose
// of the dance (checked).
TEST(RecognizeOnDemo, KnownComponentsFromExtractedKeyposesPin) {
  SynthOptions o;
  o.music = false;
  auto dance = synthesize_dance(o);
  ASSERT_TRUE(dance.ok());
  std::vector<StyleTake> takes;
  for (size_t p = 0; p < dance->performers.size(); ++p) {
    auto motion = prepare_body_motion(dance->performers[p]);
    ASSERT_TRUE(motion.ok());
    auto extracted = extract_keyposes(*motion, dance->beats);
    ASSERT_TRUE(extracted.ok());
    // The take trimmed to the dance, as a user would: the ready pose before and after is still, and its
    // stillness gives keyposes that belong to no cycle.
    const std::vector<int>& truth = dance->truth.performers[p].keypose_frames;
    std::vector<int> frames;
    for (const Keypose& k : extracted->keyposes)
      if (k.frame >= truth.front() - 6 && k.frame <= truth.back() + 6) frames.push_back(k.frame);
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    ASSERT_FALSE(frames.empty());
    // The first extracted keypose should be the dance's first (truth frame within 6 frames, 0.1 s).
    EXPECT_NEAR(frames.front(), truth.front(), 6) << "performer " << p;
    takes.push_back({motion->positions.cast<double>(), frames, testing::demo_person(static_cast<int>(p))});
  }
  auto r = recognize_takes(takes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->model.tasks.size(), 8u);  // the cycle found is the dance's
  std::printf("Table 4.1 (demo, extracted keyposes and found cycle)\n");
  std::printf("| Task recognition                   | %5d | %5d |\n", r->task->probes, r->task->correct);
  std::printf("| Person recognition                 | %5d | %5d |\n", r->person->probes, r->person->correct);
  // Measured when written: 33 keyposes per performer found, 192/192 tasks, 173/192 people (90.1 %).
  EXPECT_EQ(r->task->probes, 192);
  EXPECT_GE(r->task->accuracy().value_or(0), 0.97);
  EXPECT_GE(r->person->accuracy().value_or(0), 0.84);
}

}  // namespace
}  // namespace keypose
