// Synthetic style samples with a known answer for the style tests: every sample is a task pattern plus a
// person's offset plus a little per-cycle noise, so the task and the person are separable factors.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/body/body_model.h"
#include "core/style/style_types.h"

namespace keypose::testing {

constexpr int kClusterFrames = 8;
constexpr int kClusterLength = kClusterFrames * 3 * kBodyMarkerCount;

// Deterministic values in [-1, 1].
inline Eigen::VectorXd cluster_pattern(unsigned seed) {
  Eigen::VectorXd v(kClusterLength);
  unsigned x = seed * 2654435761u + 12345u;
  for (int i = 0; i < kClusterLength; ++i) {
    x = x * 1664525u + 1013904223u;
    v[i] = static_cast<double>(x >> 8) / (1u << 23) - 1.0;
  }
  return v;
}

// Labelled "person <p>" and "task <t>".
inline StyleSample cluster_sample(int person, int task, int cycle, double noise = 0.05) {
  return {cluster_pattern(100 + task) + 0.5 * cluster_pattern(200 + person) +
              noise * cluster_pattern(1000 + 97 * cycle + 13 * person + task),
          "person " + std::to_string(person), "task " + std::to_string(task)};
}

inline std::vector<StyleSample> cluster_cycle(int cycle, int people, int tasks, int without_person = -1,
                                              int without_task = -1) {
  std::vector<StyleSample> out;
  for (int p = 0; p < people; ++p)
    for (int t = 0; t < tasks; ++t)
      if (p != without_person && t != without_task) out.push_back(cluster_sample(p, t, cycle));
  return out;
}

}  // namespace keypose::testing
