// The style experiment's procedure on synthetic inputs with a known answer: the roles of the segments
// (assign_segment_roles), the cutting of takes (cut_style_segments), and recognize_segments' results, the
// "correct" rule, the confusion counts and the accuracies.
#include <algorithm>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/style/assign_segment_roles.h"
#include "core/style/cut_style_segments.h"
#include "core/style/recognize_segments.h"
#include "style_clusters_for_tests.h"

namespace keypose {
namespace {

using testing::cluster_sample;

StyleSegment segment(int person, int task, int cycle, SegmentRole role = SegmentRole::kProbe) {
  const StyleSample s = cluster_sample(person, task, cycle);
  StyleSegment out;
  out.take = person;
  out.range.task = task;
  out.range.cycle = cycle;
  out.task = s.task;
  out.person = s.person;
  out.role = role;
  out.vector = s.vector;
  return out;
}

// people × tasks segments per cycle, cycles 0..cycles-1, all probes (roles are set by the test).
std::vector<StyleSegment> grid(int people, int tasks, int cycles) {
  std::vector<StyleSegment> out;
  for (int c = 0; c < cycles; ++c)
    for (int p = 0; p < people; ++p)
      for (int t = 0; t < tasks; ++t) out.push_back(segment(p, t, c));
  return out;
}

int count_role(const std::vector<StyleSegment>& segments, SegmentRole role) {
  return static_cast<int>(
      std::count_if(segments.begin(), segments.end(), [&](const StyleSegment& s) { return s.role == role; }));
}

int total(const std::vector<int>& counts) {
  return std::accumulate(counts.begin(), counts.end(), 0);
}

int diagonal(const Confusion& c) {
  const int n = static_cast<int>(c.labels.size());
  int sum = 0;
  for (int k = 0; k < n; ++k) sum += c.counts[k * n + k];
  return sum;
}

TEST(AssignSegmentRoles, FirstOfEachCellInTheTrainCycleTrainsAndTheNextCycleValidates) {
  std::vector<StyleSegment> segments = grid(3, 2, 3);
  segments.push_back(segment(0, 0, 1));  // a second (person 0, task 0) in cycle 1
  segments.push_back(segment(1, 1, 0));  // a second (person 1, task 1) in the train cycle: a probe
  StyleOptions o;
  o.train_cycle = 1;
  o.alien = true;
  auto r = assign_segment_roles(segments, o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(count_role(*r, SegmentRole::kTrain), 6);
  EXPECT_EQ(count_role(*r, SegmentRole::kValidation), 6);  // cycle 2, the first after the train cycle
  EXPECT_EQ(r->back().role, SegmentRole::kProbe);
  for (const StyleSegment& s : *r) {
    if (s.role == SegmentRole::kTrain) EXPECT_EQ(s.range.cycle, 1);
    if (s.role == SegmentRole::kValidation) EXPECT_EQ(s.range.cycle, 2);
  }
  // The last cycle trains: the validation cycle wraps to the first.
  o.train_cycle = 2;
  auto wrapped = assign_segment_roles(segments, o);
  ASSERT_TRUE(wrapped.ok());
  for (const StyleSegment& s : *wrapped)
    if (s.role == SegmentRole::kValidation) EXPECT_EQ(s.range.cycle, 0);
  EXPECT_EQ(count_role(*wrapped, SegmentRole::kValidation), 7);  // cycle 0 has the extra (1, 1)
  // Without alien nothing validates.
  o.alien = false;
  EXPECT_EQ(count_role(*assign_segment_roles(segments, o), SegmentRole::kValidation), 0);
}

TEST(AssignSegmentRoles, LeftOutAndUnlabelledSegmentsAreOnlyProbed) {
  std::vector<StyleSegment> segments = grid(3, 2, 2);
  segments[0].person.reset();  // person 0, task 0, cycle 0 without a label
  StyleOptions o;
  o.alien = true;
  o.leave_out_person = "person 1";
  o.leave_out_task = "task 1";
  auto r = assign_segment_roles(segments, o);
  ASSERT_TRUE(r.ok());
  for (const StyleSegment& s : *r) {
    const bool kept = s.person && *s.person != "person 1" && s.task != "task 1";
    EXPECT_EQ(s.role != SegmentRole::kProbe, kept) << (s.person ? *s.person : "none") << " " << s.task;
  }
  EXPECT_EQ(count_role(*r, SegmentRole::kTrain), 1);  // person 2, task 0
}

TEST(AssignSegmentRoles, NamesTheCycleWithNothingToTrainOn) {
  StyleOptions late;
  late.train_cycle = 5;
  auto none = assign_segment_roles(grid(2, 2, 2), late);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().code, ErrorCode::kNotEnoughData);
  EXPECT_NE(none.error().message.find("cycle 6"), std::string::npos) << none.error().message;
  StyleOptions negative;
  negative.train_cycle = -1;
  EXPECT_EQ(assign_segment_roles(grid(2, 2, 2), negative).error().code, ErrorCode::kInvalidArgument);
}

TEST(CutStyleSegments, LabelsEachSegmentWithItsPlaceInTheCycleAndTheTakesPerson) {
  // Two takes of the clusters' motion laid out as frames: 4 keyposes per cycle, 2 cycles.
  const int frames_per_segment = 5, segments_per_take = 8;
  StyleTake a, b;
  for (StyleTake* take : {&a, &b}) {
    take->positions = MatrixRX(frames_per_segment * segments_per_take + 1, 3 * kBodyMarkerCount);
    for (int f = 0; f < take->positions.rows(); ++f)
      take->positions.row(f) =
          testing::cluster_pattern(f % (4 * frames_per_segment)).head(3 * kBodyMarkerCount);
    for (int k = 0; k <= segments_per_take; ++k) take->keypose_frames.push_back(k * frames_per_segment);
  }
  a.person = "A";
  StyleOptions o;
  o.segmentation.period = 4;
  o.vector.frames = 6;
  auto cut = cut_style_segments({a, b}, o);
  ASSERT_TRUE(cut.ok()) << cut.error().message;
  ASSERT_EQ(cut->size(), 16u);
  const StyleSegment& sixth = (*cut)[5];
  EXPECT_EQ(sixth.task, "T2");
  EXPECT_EQ(sixth.range.cycle, 1);
  EXPECT_EQ(sixth.range.start_frame, 25);
  EXPECT_EQ(sixth.range.end_frame, 30);
  EXPECT_EQ(sixth.person, std::optional<std::string>("A"));
  EXPECT_EQ(sixth.truth(kTaskMode), std::optional<std::string>("T2"));
  EXPECT_EQ(sixth.vector.size(), 6 * 3 * kBodyMarkerCount);
  // The take without a person: recognised, but no truth in either mode.
  const StyleSegment& unlabelled = (*cut)[13];
  EXPECT_EQ(unlabelled.take, 1);
  EXPECT_EQ(unlabelled.task, "T2");
  EXPECT_FALSE(unlabelled.truth(kTaskMode));
  EXPECT_FALSE(unlabelled.truth(kPeopleMode));

  b.person = "B";
  b.positions(3, 7) = std::numeric_limits<double>::quiet_NaN();
  auto bad = cut_style_segments({a, b}, o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("takes[1] ('B')"), std::string::npos) << bad.error().message;
}

TEST(RecognizeSegments, KnownClustersOfOtherCyclesAreAllRecognisedAndCounted) {
  std::vector<StyleSegment> segments = grid(4, 5, 3);
  for (StyleSegment& s : segments)
    if (s.range.cycle == 0) s.role = SegmentRole::kTrain;
  segments.push_back(segment(1, 2, 4));
  segments.back().person.reset();  // no truth: recognised, not counted
  segments.back().task_is_truth = false;
  auto r = recognize_segments(segments);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->model.people.size(), 4u);
  EXPECT_EQ(r->model.tasks.size(), 5u);
  EXPECT_EQ(r->segments.size(), segments.size());
  for (const ModeRecognition* m : {&*r->task, &*r->person}) {
    EXPECT_EQ(m->segments.size(), segments.size());
    EXPECT_EQ(m->probes,
              40);  // cycles 1 and 2; the training cycle and the unlabelled segment are not counted
    EXPECT_EQ(m->correct, 40);
    EXPECT_EQ(m->accuracy(), std::optional<double>(1.0));
    EXPECT_EQ(m->confusion.labels, m->labels);  // no "new" without alien and unseen truths
    EXPECT_EQ(total(m->confusion.counts), 40);
    EXPECT_EQ(diagonal(m->confusion), 40);
    EXPECT_FALSE(m->segments.back().correct.has_value());
    EXPECT_TRUE(m->trained.empty());
  }
  EXPECT_EQ(r->task->segments.back().predicted, 2);   // "task 2", though not counted
  EXPECT_EQ(r->task->nearest_neighbour_correct, 40);  // well separated clusters: the baseline too
  EXPECT_GT(r->recognition_ms, 0);
}

TEST(RecognizeSegments, AlienRecognitionDeclaresALeftOutPersonNewAndCountsItCorrect) {
  std::vector<StyleSegment> segments = grid(5, 4, 4);
  StyleOptions o;
  o.alien = true;
  o.leave_out_person = "person 2";
  o.person_threshold_share = 0.3;  // the clusters' noise scatters the variation by about ±15 %
  o.trained_statistic = TrainedStatistic::kLargest;
  o.recognize_tasks = false;
  auto roles = assign_segment_roles(segments, o);
  ASSERT_TRUE(roles.ok());
  auto r = recognize_segments(*roles, o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FALSE(r->task.has_value());
  const ModeRecognition& m = *r->person;
  EXPECT_EQ(m.labels.size(), 4u);
  EXPECT_EQ(m.trained.size(), 4u);
  EXPECT_EQ(r->validation_segments, 16);
  ASSERT_EQ(m.confusion.labels.back(), "new");
  const int n = static_cast<int>(m.confusion.labels.size());
  for (size_t i = 0; i < r->segments.size(); ++i) {
    const StyleSegment& s = r->segments[i];
    const SegmentRecognition& x = m.segments[i];
    if (*s.person != "person 2") continue;
    EXPECT_FALSE(x.truth_in_model);
    EXPECT_TRUE(x.new_category) << "cycle " << s.range.cycle << " " << s.task;
    EXPECT_EQ(x.predicted, -1);
    EXPECT_EQ(x.correct, std::optional<bool>(true));
  }
  EXPECT_EQ(m.confusion.counts[n * n - 1], 16);  // the left-out person's 16 segments: new row, new column
  EXPECT_EQ(total(m.confusion.counts), m.probes);
  EXPECT_EQ(diagonal(m.confusion), m.correct);
  EXPECT_EQ(m.probes, 16 + 4 * 4 * 2);  // the left-out person's every cycle, the others' cycles 3 and 4
  EXPECT_GE(m.correct, m.probes - 2);
}

TEST(RecognizeSegments, WithoutAlienAnUnseenTruthIsNeverCorrect) {
  std::vector<StyleSegment> segments = grid(3, 3, 2);
  StyleOptions o;
  o.leave_out_task = "task 1";
  auto r = recognize_segments(*assign_segment_roles(segments, o), o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const ModeRecognition& m = *r->task;
  EXPECT_EQ(m.confusion.labels, (std::vector<std::string>{"task 0", "task 2", "new"}));
  for (size_t i = 0; i < segments.size(); ++i)
    if (segments[i].task == "task 1") {
      EXPECT_GE(m.segments[i].predicted, 0);
      EXPECT_EQ(m.segments[i].correct, std::optional<bool>(false));
    }
  EXPECT_EQ(m.probes, 6 + 6);  // task 1 of both cycles, tasks 0 and 2 of cycle 2
  EXPECT_EQ(m.correct, 6);
  EXPECT_EQ(m.confusion.counts[2 * 3 + 2], 0);  // nothing predicted new
}

TEST(RecognizeSegments, RejectsABadShareAndAlienWithoutASecondCycle) {
  std::vector<StyleSegment> segments = grid(2, 2, 1);
  for (StyleSegment& s : segments) s.role = SegmentRole::kTrain;
  StyleOptions share;
  share.task_threshold_share = 1.5;
  auto bad = recognize_segments(segments, share);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(bad.error().message.find("task threshold share"), std::string::npos) << bad.error().message;
  StyleOptions alien;
  alien.alien = true;
  auto lonely = recognize_segments(segments, alien);
  ASSERT_FALSE(lonely.ok());
  EXPECT_EQ(lonely.error().code, ErrorCode::kNotEnoughData);
  EXPECT_NE(lonely.error().message.find("second cycle"), std::string::npos) << lonely.error().message;
  for (StyleSegment& s : segments) s.role = SegmentRole::kProbe;
  EXPECT_EQ(recognize_segments(segments).error().code, ErrorCode::kNotEnoughData);
}

}  // namespace
}  // namespace keypose
