// The method's experiments (dissertation 4.5, Tables 4.1-4.3) on the built-in demo: 8 performers with their
// own style, 4 cycles of 8 keyposes, segments from the ground-truth keyposes. Prints the tables; asserts the
// accuracies measured when this test was written, less a margin.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/keypose/extract_keyposes.h"
#include "core/style/build_tensor_model.h"
#include "core/style/nearest_neighbour.h"
#include "core/style/recognize_alien.h"
#include "core/style/recognize_known.h"
#include "core/style/segment_tasks.h"
#include "core/style/trained_variation.h"
#include "style_demo_for_tests.h"

namespace keypose {
namespace {

using testing::DemoSample;

const std::vector<DemoSample>& demo() {
  static const std::vector<DemoSample> samples = testing::demo_style_samples();
  return samples;
}

// The samples of one cycle, leaving out one performer or one task (-1: none).
std::vector<StyleSample> select(int cycle, int without_performer = -1, int without_task = -1) {
  std::vector<StyleSample> out;
  for (const DemoSample& d : demo())
    if (d.cycle == cycle && d.performer != without_performer && d.task != without_task)
      out.push_back(d.sample);
  return out;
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

void print_row(const char* category, const Tally& t) {
  std::printf("| %-34s | %5d | %5d | %6.2f %% |\n", category, t.probes, t.correct, 100 * t.accuracy());
}

TEST(RecognizeOnDemo, KnownComponentsTable41) {
  auto model = build_tensor_model(select(0));
  ASSERT_TRUE(model.ok()) << model.error().message;
  Tally task, person, nn_task, nn_person;
  for (const DemoSample& d : demo()) {
    if (d.cycle == 0) continue;
    auto t = recognize_known(*model, kTaskMode, d.sample.vector);
    auto p = recognize_known(*model, kPeopleMode, d.sample.vector);
    auto nt = nearest_neighbour(*model, kTaskMode, d.sample.vector);
    auto np = nearest_neighbour(*model, kPeopleMode, d.sample.vector);
    ASSERT_TRUE(t.ok() && p.ok() && nt.ok() && np.ok());
    task.add(model->tasks[t->predicted] == d.sample.task);
    person.add(model->people[p->predicted] == d.sample.person);
    nn_task.add(model->tasks[nt->predicted] == d.sample.task);
    nn_person.add(model->people[np->predicted] == d.sample.person);
  }
  std::printf("Table 4.1 (demo): train cycle 1, probe cycles 2-4\n");
  print_row("Task recognition", task);
  print_row("Person recognition", person);
  print_row("Task, nearest neighbour", nn_task);
  print_row("Person, nearest neighbour", nn_person);
  // Measured when written: 192/192, 171/192 (89.1 %); nearest neighbour 192/192, 150/192 (78.1 %).
  EXPECT_GE(task.accuracy(), 0.97);
  EXPECT_GE(person.accuracy(), 0.84);
  EXPECT_GT(person.accuracy(), nn_person.accuracy());
}

TEST(RecognizeOnDemo, AlienComponentsTables42And43) {
  Tally new_person, new_task, known_person_kept, known_task_kept, task_alien_person, task_known_person,
      task_alien_person_largest, task_known_person_largest;
  for (int left = 0; left < 8; ++left) {
    // New person: performer `left` is not in the model.
    auto model = build_tensor_model(select(0, left));
    ASSERT_TRUE(model.ok()) << model.error().message;
    auto trained_people = trained_variation(*model, kPeopleMode, select(1, left));
    ASSERT_TRUE(trained_people.ok()) << trained_people.error().message;
    auto trained_tasks = trained_variation(*model, kTaskMode, select(1, left));
    ASSERT_TRUE(trained_tasks.ok()) << trained_tasks.error().message;
    auto trained_tasks_largest =
        trained_variation(*model, kTaskMode, select(1, left), {}, TrainedStatistic::kLargest);
    ASSERT_TRUE(trained_tasks_largest.ok());
    AlienOptions task_options;
    task_options.threshold_share = 0.12;
    for (const DemoSample& d : demo()) {
      if (d.cycle != 2) continue;
      auto a = recognize_alien(*model, kPeopleMode, d.sample.vector, *trained_people);
      ASSERT_TRUE(a.ok());
      auto t = recognize_alien(*model, kTaskMode, d.sample.vector, *trained_tasks, task_options);
      ASSERT_TRUE(t.ok());
      auto tl = recognize_alien(*model, kTaskMode, d.sample.vector, *trained_tasks_largest, task_options);
      ASSERT_TRUE(tl.ok());
      const bool task_right = !t->new_category && model->tasks[t->predicted] == d.sample.task;
      const bool task_right_largest = !tl->new_category && model->tasks[tl->predicted] == d.sample.task;
      if (d.performer == left) {
        new_person.add(a->new_category);
        task_alien_person.add(task_right);
        task_alien_person_largest.add(task_right_largest);
      } else {
        known_person_kept.add(!a->new_category && model->people[a->predicted] == d.sample.person);
        task_known_person.add(task_right);
        task_known_person_largest.add(task_right_largest);
      }
    }
    // New task: task `left` is not in the model.
    auto task_model = build_tensor_model(select(0, -1, left));
    ASSERT_TRUE(task_model.ok()) << task_model.error().message;
    auto trained = trained_variation(*task_model, kTaskMode, select(1, -1, left));
    ASSERT_TRUE(trained.ok()) << trained.error().message;
    for (const DemoSample& d : demo()) {
      if (d.cycle != 2) continue;
      auto a = recognize_alien(*task_model, kTaskMode, d.sample.vector, *trained);
      ASSERT_TRUE(a.ok());
      if (d.task == left)
        new_task.add(a->new_category);
      else
        known_task_kept.add(!a->new_category && task_model->tasks[a->predicted] == d.sample.task);
    }
  }
  std::printf("Table 4.2 (demo): leave one out, train cycle 1, trained values cycle 2, probe cycle 3\n");
  print_row("New task recognition", new_task);
  print_row("New person recognition", new_person);
  print_row("(known task recognised, eps 0.05)", known_task_kept);
  print_row("(known person recognised, eps 0.05)", known_person_kept);
  std::printf("Table 4.3 (demo): task recognition, eps 0.12, trained value = mean (largest)\n");
  print_row("Task recognition of alien person", task_alien_person);
  print_row("Task recognition of known person", task_known_person);
  print_row("(alien person, largest)", task_alien_person_largest);
  print_row("(known person, largest)", task_known_person_largest);
  // Measured when written: new task 64/64, new person 48/64 (75 %), known tasks kept 364/448 (81.3 %),
  // known people kept 281/448 (62.7 %); Table 4.3 40/64 (62.5 %) and 383/448 (85.5 %) with the mean,
  // 55/64 (85.9 %) and 435/448 (97.1 %) with the largest trained value.
  EXPECT_GE(new_task.accuracy(), 0.95);
  EXPECT_GE(new_person.accuracy(), 0.65);
  EXPECT_GE(known_task_kept.accuracy(), 0.75);
  EXPECT_GE(known_person_kept.accuracy(), 0.55);
  EXPECT_GE(task_alien_person.accuracy(), 0.5);
  EXPECT_GE(task_known_person.accuracy(), 0.8);
  EXPECT_GE(task_alien_person_largest.accuracy(), 0.78);
  EXPECT_GE(task_known_person_largest.accuracy(), 0.92);
}

// The whole chain without the ground truth's keyposes: keyposes extracted from the motion and the beats
// (the take trimmed to the dance's first..last keypose), the cycle and the tasks found by segment_tasks, then
// Table 4.1's protocol. Tasks are numbered from each performer's first extracted keypose, so they agree
// between performers only when every extraction starts on the same keypose of the dance (checked).
TEST(RecognizeOnDemo, KnownComponentsFromExtractedKeyposes) {
  SynthOptions o;
  o.music = false;
  auto dance = synthesize_dance(o);
  ASSERT_TRUE(dance.ok());
  std::vector<StyleSample> train, probes;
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
    auto segments = segment_tasks(motion->positions, frames);
    ASSERT_TRUE(segments.ok()) << segments.error().message;
    ASSERT_FALSE(segments->empty());
    // The first extracted keypose should be the dance's first (truth frame within 6 frames, 0.1 s).
    EXPECT_NEAR(segments->front().start_frame, dance->truth.performers[p].keypose_frames[0], 6)
        << "performer " << p;
    for (const TaskSegment& s : *segments) {
      auto v = style_vector(motion->positions, s.start_frame, s.end_frame);
      ASSERT_TRUE(v.ok());
      StyleSample sample{*v, "P" + std::to_string(p + 1), "T" + std::to_string(s.task + 1)};
      if (s.cycle == 0)
        train.push_back(sample);
      else
        probes.push_back(sample);
    }
  }
  auto model = build_tensor_model(train);
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->tasks.size(), 8u);  // the cycle found is the dance's
  Tally task, person;
  for (const StyleSample& probe : probes) {
    auto t = recognize_known(*model, kTaskMode, probe.vector);
    auto q = recognize_known(*model, kPeopleMode, probe.vector);
    ASSERT_TRUE(t.ok() && q.ok());
    task.add(model->tasks[t->predicted] == probe.task);
    person.add(model->people[q->predicted] == probe.person);
  }
  std::printf("Table 4.1 (demo, extracted keyposes and found cycle)\n");
  print_row("Task recognition", task);
  print_row("Person recognition", person);
  // Measured when written: 33 keyposes per performer found, 192/192 tasks, 173/192 people (90.1 %).
  EXPECT_EQ(probes.size(), 192u);
  EXPECT_GE(task.accuracy(), 0.97);
  EXPECT_GE(person.accuracy(), 0.84);
}

}  // namespace
}  // namespace keypose
