// Where tests find the real data of ../shared/data, and how they skip or fail without it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/types.h"

namespace keypose::testing {

// $KEYPOSE_DATA, else <repo>/../shared/data. Empty when the folder does not exist.
std::string data_dir();

// The full path of a file under the data folder, or "" when it is absent.
std::string data_path(const std::string& relative);

std::vector<std::uint8_t> read_bytes(const std::string& path);

// True when KEYPOSE_REQUIRE_DATA=1: absent data is then a failure, not a skip.
bool data_required();

}  // namespace keypose::testing

// Skips the test (visibly, with the file named) when the data file is absent; fails when data is required.
#define KEYPOSE_REQUIRE_FILE(var, relative)                                               \
  const std::string var = ::keypose::testing::data_path(relative);                        \
  if (var.empty()) {                                                                      \
    if (::keypose::testing::data_required()) FAIL() << "missing test data: " << relative; \
    GTEST_SKIP() << "test data absent: " << relative << " (set KEYPOSE_DATA)";            \
  }

// Take positions are float (core/types.h): a coordinate read or mapped from a take carries float rounding,
// 6e-8 of itself (0.1 µm at 2 m). Tests of what a reader or mapper computes allow this, in metres.
inline constexpr double kFloatTakeM = 1e-6;

// Compares two Eigen expressions element-wise (in double, so a float take compares with a double body) and
// prints both sides when they differ (after manif).
#define EXPECT_EIGEN_NEAR(a, b, tol)                                                                        \
  do {                                                                                                      \
    const auto keypose_a_ = (a).template cast<double>().eval();                                             \
    const auto keypose_b_ = (b).template cast<double>().eval();                                             \
    ASSERT_EQ(keypose_a_.rows(), keypose_b_.rows());                                                        \
    ASSERT_EQ(keypose_a_.cols(), keypose_b_.cols());                                                        \
    EXPECT_TRUE(((keypose_a_ - keypose_b_).array().abs() <= (tol)).all())                                   \
        << #a " =\n"                                                                                        \
        << keypose_a_ << "\n" #b " =\n"                                                                     \
        << keypose_b_ << "\nmax difference " << (keypose_a_ - keypose_b_).array().abs().maxCoeff() << " > " \
        << (tol);                                                                                           \
  } while (0)
