// Known and alien decisions on synthetic clusters with a known answer (style_clusters_for_tests.h): every
// sample is a task pattern plus a person's offset plus a little per-cycle noise.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/body_model.h"
#include "core/style/build_tensor_model.h"
#include "core/style/recognize_alien.h"
#include "core/style/recognize_known.h"
#include "core/style/trained_variation.h"
#include "style_clusters_for_tests.h"

namespace keypose {
namespace {

using testing::cluster_cycle;
using testing::cluster_sample;
using testing::kClusterFrames;

TEST(RecognizeKnown, RecognisesTaskAndPersonOfAnotherCycle) {
  auto model = build_tensor_model(cluster_cycle(0, 4, 5));
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->people.size(), 4u);
  EXPECT_EQ(model->tasks.size(), 5u);
  for (int p = 0; p < 4; ++p)
    for (int t = 0; t < 5; ++t) {
      const StyleSample probe = cluster_sample(p, t, 1);
      auto task = recognize_known(*model, kTaskMode, probe.vector);
      ASSERT_TRUE(task.ok());
      EXPECT_EQ(model->tasks[task->predicted], probe.task);
      EXPECT_GT(task->scores[task->predicted], 0.9);
      auto person = recognize_known(*model, kPeopleMode, probe.vector);
      ASSERT_TRUE(person.ok());
      EXPECT_EQ(model->people[person->predicted], probe.person);
      RecognitionOptions coefficients;
      coefficients.metric = SubdomainMetric::kCoefficients;
      auto by_coefficients = recognize_known(*model, kPeopleMode, probe.vector, coefficients);
      ASSERT_TRUE(by_coefficients.ok());
      EXPECT_EQ(model->people[by_coefficients->predicted], probe.person);
      EXPECT_NE(by_coefficients->variation, person->variation);  // a different distance
      double total = 0;
      for (double s : person->scores) total += s;
      EXPECT_NEAR(total, 1.0, 1e-12);
    }
}

TEST(RecognizeKnown, MarkerWeightsDecideASplitVote) {
  // The probe follows task 0 on the level-1 markers and task 1 elsewhere: with all weight on level 1 it is
  // task 0, with the level weights (outer markers heavier) task 1.
  auto model = build_tensor_model(cluster_cycle(0, 3, 2));
  ASSERT_TRUE(model.ok());
  Eigen::VectorXd probe = cluster_sample(1, 1, 1).vector;
  const Eigen::VectorXd task0 = cluster_sample(1, 0, 1).vector;
  const BodyModel& body = body_model();
  Eigen::VectorXd level_one = Eigen::VectorXd::Zero(kBodyMarkerCount);
  for (int m = 0; m < kBodyMarkerCount; ++m)
    if (body.markers[m].level == 1) {
      level_one[m] = 1;
      for (int l = 0; l < kClusterFrames; ++l)
        probe.segment<3>(l * 99 + 3 * m) = task0.segment<3>(l * 99 + 3 * m);
    }
  auto by_level = recognize_known(*model, kTaskMode, probe);
  ASSERT_TRUE(by_level.ok());
  EXPECT_EQ(by_level->predicted, 1);
  RecognitionOptions o;
  o.marker_weights = level_one;
  auto by_centre = recognize_known(*model, kTaskMode, probe, o);
  ASSERT_TRUE(by_centre.ok());
  EXPECT_EQ(by_centre->predicted, 0);
  EXPECT_DOUBLE_EQ(by_centre->scores[0], 1.0);
}

// The variation of a known probe is a sum of squared noise and scatters by about ±15 % here, more than the
// method's 5 % admits; these tests are about new against known (a gap of orders of magnitude), so they use a
// wide share. The share itself is pinned by ThresholdAndTieRule.
AlienOptions wide() {
  AlienOptions o;
  o.threshold_share = 0.3;
  return o;
}

TEST(RecognizeAlien, DeclaresALeftOutPersonNewAndAdmitsKnownOnes) {
  const int left = 2;
  auto model = build_tensor_model(cluster_cycle(0, 5, 4, left));
  ASSERT_TRUE(model.ok());
  // Trained values: the largest over two other cycles (the mean of one cycle is as noisy as a probe).
  std::vector<StyleSample> validation = cluster_cycle(1, 5, 4, left), more = cluster_cycle(3, 5, 4, left);
  validation.insert(validation.end(), more.begin(), more.end());
  auto trained = trained_variation(*model, kPeopleMode, validation, {}, TrainedStatistic::kLargest);
  ASSERT_TRUE(trained.ok()) << trained.error().message;
  for (int t = 0; t < 4; ++t) {
    auto alien = recognize_alien(*model, kPeopleMode, cluster_sample(left, t, 2).vector, *trained, wide());
    ASSERT_TRUE(alien.ok());
    EXPECT_TRUE(alien->new_category) << "task " << t;
    EXPECT_EQ(alien->predicted, -1);
    auto known = recognize_alien(*model, kPeopleMode, cluster_sample(0, t, 2).vector, *trained, wide());
    ASSERT_TRUE(known.ok());
    EXPECT_FALSE(known->new_category);
    EXPECT_EQ(model->people[known->predicted], "person 0");
  }
}

TEST(RecognizeAlien, DeclaresALeftOutTaskNew) {
  const int left = 1;
  auto model = build_tensor_model(cluster_cycle(0, 4, 5, -1, left));
  ASSERT_TRUE(model.ok());
  std::vector<StyleSample> validation = cluster_cycle(1, 4, 5, -1, left),
                           more = cluster_cycle(3, 4, 5, -1, left);
  validation.insert(validation.end(), more.begin(), more.end());
  auto trained = trained_variation(*model, kTaskMode, validation, {}, TrainedStatistic::kLargest);
  ASSERT_TRUE(trained.ok());
  for (int p = 0; p < 4; ++p) {
    auto alien = recognize_alien(*model, kTaskMode, cluster_sample(p, left, 2).vector, *trained, wide());
    ASSERT_TRUE(alien.ok());
    EXPECT_TRUE(alien->new_category) << "person " << p;
    auto known = recognize_alien(*model, kTaskMode, cluster_sample(p, 3, 2).vector, *trained, wide());
    ASSERT_TRUE(known.ok());
    ASSERT_FALSE(known->new_category);
    EXPECT_EQ(model->tasks[known->predicted], "task 3");
  }
}

TEST(TrainedVariation, MeanAndLargestOfTheOtherCycles) {
  auto model = build_tensor_model(cluster_cycle(0, 3, 2));
  ASSERT_TRUE(model.ok());
  const std::vector<StyleSample> validation = {cluster_sample(1, 0, 1), cluster_sample(1, 0, 2),
                                               cluster_sample(2, 1, 1)};
  std::vector<double> v;
  for (const StyleSample& s : validation)
    v.push_back(recognize_known(*model, kPeopleMode, s.vector)->variation[s.person == "person 1" ? 1 : 2]);
  auto incomplete = trained_variation(*model, kPeopleMode, validation);
  ASSERT_FALSE(incomplete.ok());  // no validation segment of person 0
  EXPECT_NE(incomplete.error().message.find("'person 0'"), std::string::npos) << incomplete.error().message;
  std::vector<StyleSample> all = validation;
  all.push_back(cluster_sample(0, 1, 1));
  const double v0 = recognize_known(*model, kPeopleMode, all.back().vector)->variation[0];
  auto mean = trained_variation(*model, kPeopleMode, all);
  ASSERT_TRUE(mean.ok());
  EXPECT_NEAR((*mean)[0], v0, 1e-15);
  EXPECT_NEAR((*mean)[1], (v[0] + v[1]) / 2, 1e-15);
  EXPECT_NEAR((*mean)[2], v[2], 1e-15);
  auto largest = trained_variation(*model, kPeopleMode, all, {}, TrainedStatistic::kLargest);
  ASSERT_TRUE(largest.ok());
  EXPECT_NEAR((*largest)[1], std::max(v[0], v[1]), 1e-15);
}

TEST(RecognizeAlien, ThresholdAndTieRule) {
  // Trained values set by hand around the probe's variations: the share decides admission, the least
  // variation wins among the admitted.
  auto model = build_tensor_model(cluster_cycle(0, 3, 3));
  ASSERT_TRUE(model.ok());
  const Eigen::VectorXd probe = cluster_sample(0, 0, 1).vector;
  auto known = recognize_known(*model, kTaskMode, probe);
  ASSERT_TRUE(known.ok());
  const std::vector<double>& v = known->variation;
  // Category 1's trained value so that its admission needs f > 0.1: v1 (1 − f) ≤ F1 (1 + f).
  const double f1 = v[1] * 0.9 / 1.1;
  std::vector<double> trained = {v[0] * 0.5, f1, v[2] * 2};
  AlienOptions narrow;
  narrow.threshold_share = 0.05;
  auto a = recognize_alien(*model, kTaskMode, probe, trained, narrow);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->accepted, std::vector<int>{2});
  AlienOptions wide;
  wide.threshold_share = 0.12;
  auto b = recognize_alien(*model, kTaskMode, probe, trained, wide);
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(b->accepted.size(), 2u);
  EXPECT_EQ(b->predicted, v[1] < v[2] ? 1 : 2);
  EXPECT_FALSE(b->new_category);
  EXPECT_NEAR(b->ratio[2], 0.5, 1e-12);
}

TEST(StyleModel, IncompleteCorpusIsCompletedAndRecognisesAnotherCycle) {
  // Three of the twenty cells missing: the model completes them (and counts them), and every probe of the
  // next cycle is still recognised in both modes, the missing cells' probes too.
  std::vector<StyleSample> samples;
  for (const StyleSample& s : cluster_cycle(0, 4, 5))
    if (!((s.person == "person 0" && s.task == "task 0") || (s.person == "person 2" && s.task == "task 3") ||
          (s.person == "person 3" && s.task == "task 1")))
      samples.push_back(s);
  auto model = build_tensor_model(samples);
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->filled_cells, 3);
  ASSERT_EQ(model->observed.size(), 20u);
  const auto at = [&](const std::string& person, const std::string& task) {
    const auto j = std::find(model->people.begin(), model->people.end(), person) - model->people.begin();
    const auto k = std::find(model->tasks.begin(), model->tasks.end(), task) - model->tasks.begin();
    return model->observed[j + 4 * k];
  };
  EXPECT_FALSE(at("person 0", "task 0"));
  EXPECT_FALSE(at("person 3", "task 1"));
  EXPECT_TRUE(at("person 1", "task 0"));
  for (int p = 0; p < 4; ++p)
    for (int t = 0; t < 5; ++t) {
      const StyleSample probe = cluster_sample(p, t, 1);
      auto task = recognize_known(*model, kTaskMode, probe.vector);
      ASSERT_TRUE(task.ok());
      EXPECT_EQ(model->tasks[task->predicted], probe.task);
      auto person = recognize_known(*model, kPeopleMode, probe.vector);
      ASSERT_TRUE(person.ok());
      EXPECT_EQ(model->people[person->predicted], probe.person);
    }
}

TEST(StyleModel, RejectsBadInput) {
  EXPECT_EQ(build_tensor_model({}).error().code, ErrorCode::kEmptyInput);
  auto incomplete = cluster_cycle(0, 2, 2);
  incomplete.pop_back();
  TensorModelOptions refuse;
  refuse.complete_missing = false;
  auto missing = build_tensor_model(incomplete, refuse);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kNotEnoughData);
  EXPECT_NE(missing.error().message.find("task 1' by 'person 1"), std::string::npos)
      << missing.error().message;
  auto twice = cluster_cycle(0, 2, 2);
  twice.push_back(twice[0]);
  EXPECT_EQ(build_tensor_model(twice).error().code, ErrorCode::kInvalidArgument);
  auto model = build_tensor_model(cluster_cycle(0, 2, 2));
  ASSERT_TRUE(model.ok());
  EXPECT_EQ(recognize_known(*model, kTaskMode, Eigen::VectorXd::Zero(5)).error().code,
            ErrorCode::kInvalidArgument);
  EXPECT_EQ(recognize_known(*model, kPositionMode, cluster_sample(0, 0, 1).vector).error().code,
            ErrorCode::kInvalidArgument);
  EXPECT_EQ(recognize_alien(*model, kTaskMode, cluster_sample(0, 0, 1).vector, {1.0}).error().code,
            ErrorCode::kInvalidArgument);
  auto no_validation = trained_variation(*model, kPeopleMode, {cluster_sample(0, 0, 1)});
  ASSERT_FALSE(no_validation.ok());
  EXPECT_EQ(no_validation.error().code, ErrorCode::kNotEnoughData);
}

}  // namespace
}  // namespace keypose
