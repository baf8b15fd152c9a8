// The ChoreoNet figure clips of ../shared/data/choreonet for the style tests: movement_interval.csv's rows
// whose C3D is in the snapshot ("<dance>-<figure>-<instance>" tags; "NIL" rows skipped), and the prepared
// body motion of each file, read once.
#pragma once

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/io/read_c3d.h"
#include "support/test_data.h"

namespace keypose::testing {

struct ChoreoNetClip {
  std::string file;    // the C3D's name without .c3d ("14", "ll_qq_02_2")
  std::string figure;  // "<dance>-<figure>", e.g. "T-3": the task
  int instance = 0;
  int start = 0, end = 0;  // 80 Hz frames, both included (the csv's end is exclusive)
};

// In csv order. Empty when the csv is absent.
inline std::vector<ChoreoNetClip> choreonet_clips(const std::string& csv) {
  std::vector<ChoreoNetClip> out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
    EXPECT_EQ(c.size(), 7u) << line;
    if (c.size() != 7) continue;
    const std::string& tag = c[1];
    if (std::count(tag.begin(), tag.end(), '-') != 2) continue;         // "NIL"
    if (data_path("choreonet/c3d/" + c[0] + ".c3d").empty()) continue;  // not in the snapshot
    const auto last = tag.rfind('-');
    out.push_back({c[0], tag.substr(0, last), std::stoi(tag.substr(last + 1)),
                   static_cast<int>(std::stod(c[4])), static_cast<int>(std::stod(c[5])) - 1});
  }
  return out;
}

// The prepared body motion (#frames by 3·33) of a ChoreoNet C3D, cached across calls.
inline const MatrixRX& choreonet_motion(const std::string& file) {
  static std::map<std::string, MatrixRX> cache;
  auto found = cache.find(file);
  if (found != cache.end()) return found->second;
  auto take = read_c3d(read_bytes(data_path("choreonet/c3d/" + file + ".c3d")));
  EXPECT_TRUE(take.ok()) << file;
  MatrixRX positions;
  if (take) {
    auto motion = prepare_body_motion(*take);
    EXPECT_TRUE(motion.ok()) << file;
    if (motion) positions = motion->positions.cast<double>();
  }
  return cache.emplace(file, std::move(positions)).first->second;
}

}  // namespace keypose::testing
