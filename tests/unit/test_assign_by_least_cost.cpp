#include "core/body/assign_by_least_cost.h"

#include <algorithm>
#include <numeric>

#include <gtest/gtest.h>

namespace keypose {
namespace {

double total(const Eigen::MatrixXd& cost, const std::vector<int>& a) {
  double s = 0;
  for (int r = 0; r < static_cast<int>(a.size()); ++r) s += cost(r, a[r]);
  return s;
}

TEST(AssignByLeastCost, FindsTheCheapestAssignmentOfAllPermutations) {
  Eigen::MatrixXd cost(4, 4);
  cost << 9, 2, 7, 8, 6, 4, 3, 7, 5, 8, 1, 8, 7, 6, 9, 4;
  std::vector<int> perm(4);
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e9;
  do best = std::min(best, total(cost, perm));
  while (std::next_permutation(perm.begin(), perm.end()));
  const auto a = assign_by_least_cost(cost);
  EXPECT_DOUBLE_EQ(total(cost, a), best);
  EXPECT_DOUBLE_EQ(best, 13.0);
}

TEST(AssignByLeastCost, UsesEachColumnOnceWhenThereAreMoreColumnsThanRows) {
  Eigen::MatrixXd cost(2, 3);
  cost << 1, 0, 5, 1, 0, 5;  // both rows want column 1: one gets it, the other the next cheapest
  const auto a = assign_by_least_cost(cost);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_NE(a[0], a[1]);
  EXPECT_DOUBLE_EQ(total(cost, a), 1.0);
}

}  // namespace
}  // namespace keypose
