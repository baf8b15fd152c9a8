// Small helpers the reader tests share: bytes from inline text, and a joint's position by its label.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "core/types.h"

namespace keypose::testing {

inline std::vector<std::uint8_t> bytes_of(const std::string& text) {
  return {text.begin(), text.end()};
}

// -1 when the take has no such label.
inline int label_index(const Take& take, const std::string& name) {
  for (int i = 0; i < take.marker_count(); ++i)
    if (take.labels[i] == name) return i;
  return -1;
}

// The position of the labelled marker or joint at a frame; NaN (and a failed expectation) when it is absent.
inline Eigen::Vector3d joint_at(const Take& take, const std::string& name, int frame) {
  const int i = label_index(take, name);
  EXPECT_GE(i, 0) << name;
  if (i < 0) return Eigen::Vector3d::Constant(NAN);
  return take.positions.block<1, 3>(frame, 3 * i).transpose().cast<double>();
}

}  // namespace keypose::testing
