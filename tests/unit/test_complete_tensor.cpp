// complete_tensor on tensors made by the model it fits (d_jk = G (t̃_k ⊗ p̃_j)), so the missing cells have a
// known answer, and on bad input.
#include <vector>

#include <gtest/gtest.h>

#include "core/style/complete_tensor.h"

namespace keypose {
namespace {

// #positions × 4 people × 5 tasks from a random core with person rank 1 and full task rank, deterministic.
Tensor3 multilinear(int positions = 30) {
  const int people = 4, tasks = 5;
  std::srand(7);
  const Eigen::MatrixXd g = Eigen::MatrixXd::Random(positions, 2 * tasks);
  Eigen::MatrixXd p(people, 2), t(tasks, tasks);
  p.col(0).setOnes();
  p.col(1) << -1.0, 0.3, 0.8, 1.5;
  t.col(0).setOnes();
  t.rightCols(tasks - 1) = Eigen::MatrixXd::Random(tasks, tasks - 1);
  Tensor3 out(positions, people, tasks);
  for (int j = 0; j < people; ++j)
    for (int k = 0; k < tasks; ++k)
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < tasks; ++b)
          for (int i = 0; i < positions; ++i) out(i, j, k) += g(i, a + 2 * b) * p(j, a) * t(k, b);
  return out;
}

std::vector<bool> all_but(const std::vector<std::pair<int, int>>& missing, int people = 4, int tasks = 5) {
  std::vector<bool> observed(static_cast<size_t>(people) * tasks, true);
  for (auto [j, k] : missing) observed[j + people * k] = false;
  return observed;
}

double cell_error(const Tensor3& a, const Tensor3& b, int j, int k) {
  double sum = 0;
  for (int i = 0; i < a.dims[0]; ++i) sum += (a(i, j, k) - b(i, j, k)) * (a(i, j, k) - b(i, j, k));
  return std::sqrt(sum / a.dims[0]);
}

TEST(CompleteTensor, RecoversMissingCellsOfAMultilinearTensor) {
  const Tensor3 truth = multilinear();
  Tensor3 holed = truth;
  const std::vector<std::pair<int, int>> missing{{0, 0}, {2, 3}, {3, 1}};
  for (auto [j, k] : missing)
    for (int i = 0; i < truth.dims[0]; ++i) holed(i, j, k) = 99;  // ignored
  TensorCompletionOptions o;
  o.person_rank = 1;
  o.ridge = 1e-8;
  o.max_iterations = 2000;
  o.tolerance = 1e-14;
  auto c = complete_tensor(holed, all_but(missing), o);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->filled, 3);
  EXPECT_EQ(c->people.cols(), 2);
  EXPECT_EQ(c->tasks.cols(), 5);  // full task rank
  EXPECT_LT(c->observed_rms, 1e-3);
  // The data's typical size is about 1; the filled cells land within a small share of it.
  for (auto [j, k] : missing) EXPECT_LT(cell_error(c->completed, truth, j, k), 0.02) << j << "," << k;
  EXPECT_EQ(c->completed(5, 1, 1), truth(5, 1, 1));  // an observed cell is kept as given
}

TEST(CompleteTensor, BeatsTheAdditiveFillWhereThePersonChangesTheTaskShape) {
  const Tensor3 truth = multilinear();
  TensorCompletionOptions o;
  o.person_rank = 1;
  auto c = complete_tensor(truth, all_but({{3, 2}}), o);
  ASSERT_TRUE(c.ok());
  // The additive fill: task 2's mean over people 0-2 plus person 3's mean offset over the other tasks.
  Tensor3 additive = truth;
  for (int i = 0; i < truth.dims[0]; ++i) {
    double task_mean = 0, offset = 0;
    for (int j = 0; j < 3; ++j) task_mean += truth(i, j, 2) / 3;
    for (int k = 0; k < 5; ++k) {
      if (k == 2) continue;
      double mean = 0;
      for (int j = 0; j < 4; ++j) mean += truth(i, j, k) / 4;
      offset += (truth(i, 3, k) - mean) / 4;
    }
    additive(i, 3, 2) = task_mean + offset;
  }
  EXPECT_LT(cell_error(c->completed, truth, 3, 2), 0.5 * cell_error(additive, truth, 3, 2));
}

TEST(CompleteTensor, CompleteTensorIsKeptAndNothingFilled) {
  const Tensor3 truth = multilinear(12);
  auto c = complete_tensor(truth, all_but({}));
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->filled, 0);
  EXPECT_EQ(c->completed.values, truth.values);
  EXPECT_GE(c->iterations, 1);
}

TEST(CompleteTensor, RejectsBadInputWithWhatAndWhere) {
  const Tensor3 truth = multilinear(6);
  EXPECT_EQ(complete_tensor(Tensor3(), {}).error().code, ErrorCode::kEmptyInput);
  EXPECT_EQ(complete_tensor(truth, std::vector<bool>(3, true)).error().code, ErrorCode::kInvalidArgument);
  auto lonely = complete_tensor(truth, all_but({{1, 0}, {1, 1}, {1, 2}, {1, 3}, {1, 4}}));
  ASSERT_FALSE(lonely.ok());
  EXPECT_EQ(lonely.error().code, ErrorCode::kNotEnoughData);
  EXPECT_NE(lonely.error().message.find("person 1"), std::string::npos) << lonely.error().message;
  TensorCompletionOptions bad;
  bad.ridge = 0;
  EXPECT_EQ(complete_tensor(truth, all_but({}), bad).error().code, ErrorCode::kInvalidArgument);
  Tensor3 nan = truth;
  nan(0, 0, 0) = std::nan("");
  EXPECT_EQ(complete_tensor(nan, all_but({})).error().code, ErrorCode::kInvalidArgument);
  EXPECT_TRUE(complete_tensor(nan, all_but({{0, 0}})).ok());  // a missing cell's values are not read
}

}  // namespace
}  // namespace keypose
