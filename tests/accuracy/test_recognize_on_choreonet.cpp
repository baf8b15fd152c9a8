// Task recognition on real motion capture: the ChoreoNet ballroom figures (../shared/data/choreonet). A
// figure id with several instances is one task (movement_interval.csv: "<dance>-<figure>-<instance>"); the
// first instance of each goes into the tensor, the others are probes. The takes are nearly all one subject
// (vskvsk2; the short mm_tg / ll_qq takes are vskvsk), so the tensor has one "person" and only the task is
// recognised (person recognition would have two probes). The core's recognize_segments runs Table 4.1's task
// row with the nearest-neighbour baseline; the pin asserts the accuracy measured when written, less a margin.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/io/read_c3d.h"
#include "core/style/recognize_segments.h"
#include "support/test_data.h"

namespace keypose {
namespace {

struct Instance {
  std::string file;
  int instance = 0;
  int start = 0, end = 0;  // 80 Hz frames; end is exclusive in the csv
};

TEST(RecognizeOnChoreoNet, RepeatedFigureTaskAccuracyPin) {
  KEYPOSE_REQUIRE_FILE(csv, "choreonet/movement_interval.csv");
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::map<std::string, std::vector<Instance>> figures;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
    ASSERT_EQ(c.size(), 7u) << line;
    const std::string& tag = c[1];
    const auto last = tag.rfind('-');
    if (std::count(tag.begin(), tag.end(), '-') != 2) continue;                  // "NIL"
    if (testing::data_path("choreonet/c3d/" + c[0] + ".c3d").empty()) continue;  // not in the snapshot
    figures[tag.substr(0, last)].push_back({c[0], std::stoi(tag.substr(last + 1)),
                                            static_cast<int>(std::stod(c[4])),
                                            static_cast<int>(std::stod(c[5]))});
  }
  std::map<std::string, MatrixRX> motions;
  auto segment = [&](const Instance& i, const std::string& task, SegmentRole role) {
    auto found = motions.find(i.file);
    if (found == motions.end()) {
      auto take = read_c3d(testing::read_bytes(testing::data_path("choreonet/c3d/" + i.file + ".c3d")));
      EXPECT_TRUE(take.ok()) << i.file;
      auto motion = prepare_body_motion(*take);
      EXPECT_TRUE(motion.ok()) << i.file;
      found = motions.emplace(i.file, motion->positions.cast<double>()).first;
    }
    auto v = style_vector(found->second, i.start, i.end - 1);
    EXPECT_TRUE(v.ok()) << i.file << " " << v.error().message;
    StyleSegment out;
    out.range.start_frame = i.start;
    out.range.end_frame = i.end - 1;
    out.task = task;
    out.person = "dancer";
    out.role = role;
    out.vector = v.ok() ? *v : Eigen::VectorXd();
    return out;
  };
  std::vector<StyleSegment> segments;
  for (auto& [task, instances] : figures) {
    if (instances.size() < 2) continue;
    std::sort(instances.begin(), instances.end(),
              [](const Instance& a, const Instance& b) { return a.instance < b.instance; });
    for (size_t n = 0; n < instances.size(); ++n)
      segments.push_back(segment(instances[n], task, n == 0 ? SegmentRole::kTrain : SegmentRole::kProbe));
  }
  StyleOptions options;
  options.recognize_people = false;  // one person
  auto r = recognize_segments(segments, options);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const ModeRecognition& task = *r->task;
  std::printf(
      "ChoreoNet figures: %zu tasks, %d probes: tensor %d (%.1f %%), nearest neighbour %d (%.1f %%)\n",
      r->model.tasks.size(), task.probes, task.correct, 100 * task.accuracy().value_or(0),
      task.nearest_neighbour_correct, 100 * task.nearest_neighbour_accuracy().value_or(0));
  // Measured when written: 26 tasks, 46 probes, 34 correct (73.9 %); nearest neighbour 31 (67.4 %).
  EXPECT_EQ(r->model.tasks.size(), 26u);
  EXPECT_EQ(task.probes, 46);
  EXPECT_GE(task.accuracy().value_or(0), 0.65);
}

}  // namespace
}  // namespace keypose
