// Retrieval quality of the archive's pose search (core/archive/nearest_poses.h, issue 24) on real dances with
// labels: ChoreoNet's ballroom figures (raw Vicon C3D at 80 Hz; movement_interval.csv gives each figure
// instance "<dance>-<figure>-<instance>" and its frames) and the dance-with-melody sequences (25 fps;
// ChoreoNet's choreography/<type>.json gives their figures and beats, the folder name the dance type
// C/R/T/W). Keyposes are found on the labelled beat grid (the figure spans divided by their beats) by the
// app's energy method; a keypose inside a figure instance is labelled with the figure. Precision@10: of a
// query keypose's 10 nearest keyposes, outside the query's own figure instance (same figure) or take (same
// dance), the share with the query's label. Both search vector kinds (search_vector.h) are measured, printed
// side by side, and pinned.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/archive/nearest_poses.h"
#include "core/archive/pose_descriptor.h"
#include "core/archive/search_poses.h"
#include "core/archive/search_vector.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/read_c3d.h"
#include "core/io/read_take.h"
#include "core/keypose/extract_keyposes.h"
#include "support/test_data.h"

namespace keypose {
namespace {

constexpr int kTop = 10;

struct LabelledPose {
  PoseDescriptor descriptor{};
  std::string take;    // the file
  std::string clip;    // the figure instance ("" outside every figure)
  std::string figure;  // "T-3" ("" outside every figure)
  std::string dance;   // C, R, T or W
};

struct Span {
  std::string clip, figure;
  double start_frame = 0, end_frame = 0;  // [start, end) in the take's frames
  int beats = 0;
};

// Keyposes of a take on the beat grid of its labelled spans, each labelled with the span it falls in.
void add_keyposes(const Take& take, const std::string& name, const std::string& dance,
                  std::vector<Span> spans, std::vector<LabelledPose>& out) {
  auto motion = prepare_body_motion(take);
  ASSERT_TRUE(motion.ok()) << name << ": " << motion.error().message;
  std::sort(spans.begin(), spans.end(),
            [](const Span& a, const Span& b) { return a.start_frame < b.start_frame; });
  BeatGrid beats;
  beats.source = BeatSource::kFile;
  for (const Span& s : spans) {
    const double period = (s.end_frame - s.start_frame) / s.beats;
    for (int k = 0; k <= s.beats; ++k) {
      const double t = (s.start_frame + k * period) / take.fps;
      if (beats.times_s.empty() || t > beats.times_s.back() + 0.1) beats.times_s.push_back(t);
    }
  }
  beats.confidence.assign(beats.times_s.size(), 1.0);
  auto keyposes = extract_keyposes(*motion, beats);
  ASSERT_TRUE(keyposes.ok()) << name << ": " << keyposes.error().message;
  const double height = pose_descriptor_body_height(*motion);
  for (const Keypose& k : keyposes->keyposes) {
    LabelledPose pose{pose_descriptor(*motion, k.frame, height), name, "", "", dance};
    for (const Span& s : spans)
      if (k.frame >= s.start_frame && k.frame < s.end_frame) {
        pose.clip = name + "/" + s.clip;
        pose.figure = s.figure;
      }
    out.push_back(pose);
  }
}

std::vector<LabelledPose> choreonet_poses() {
  std::vector<LabelledPose> out;
  const auto bytes = testing::read_bytes(testing::data_path("choreonet/movement_interval.csv"));
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  std::map<std::string, std::vector<Span>> spans;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    // Rows that are no figure (NIL) or give no beat count; lines end in CR LF.
    if (f.size() < 7 || f[1] == "NIL" || f[6].find_first_of("0123456789") == std::string::npos) continue;
    const std::string tag = f[1];
    spans[f[0]].push_back(
        {tag, tag.substr(0, tag.rfind('-')), std::stod(f[4]), std::stod(f[5]), std::stoi(f[6])});
  }
  for (const auto& [file, file_spans] : spans) {
    const std::string path = testing::data_path("choreonet/c3d/" + file + ".c3d");
    if (path.empty()) continue;  // 20.c3d is missing from the source snapshot
    auto take = read_c3d(testing::read_bytes(path));
    EXPECT_TRUE(take.ok()) << file << ": " << take.error().message;
    if (!take.ok()) continue;
    add_keyposes(*take, "choreonet/" + file, file_spans.front().figure.substr(0, 1), file_spans, out);
  }
  return out;
}

std::vector<LabelledPose> dance_with_melody_poses() {
  std::vector<LabelledPose> out;
  for (const char type : {'C', 'R', 'T', 'W'}) {
    const auto text =
        testing::read_bytes(testing::data_path(std::string("choreonet/choreography/") + type + ".json"));
    const nlohmann::json dances = nlohmann::json::parse(text.begin(), text.end());
    for (const auto& dance : dances) {
      const std::string name = dance.at("name").get<std::string>();
      const std::string path = testing::data_path("dance-with-melody/" + name + "/skeletons.json");
      if (path.empty()) continue;
      auto take = read_take(testing::read_bytes(path), path);
      EXPECT_TRUE(take.ok()) << name << ": " << take.error().message;
      if (!take.ok()) continue;
      const auto& movements = dance.at("movements");
      const auto& durations = dance.at("durations");
      int total_beats = 0;
      for (const auto& d : durations) total_beats += d.get<int>();
      const double frames_per_beat =
          (dance.at("end_pos").get<double>() - dance.at("start_pos").get<double>()) / total_beats;
      std::vector<Span> spans;
      int beat = 0;
      for (std::size_t m = 0; m < movements.size(); ++m) {
        const std::string movement = movements[m].get<std::string>();
        const int beats = durations[m].get<int>();
        const double start = beat * frames_per_beat;
        beat += beats;
        // "HOLD" and the like are no figure; their beats still count (a span without a figure).
        const bool figure = std::count(movement.begin(), movement.end(), '-') == 2;
        spans.push_back({movement + "@" + std::to_string(m),
                         figure ? movement.substr(0, movement.rfind('-')) : "", start, beat * frames_per_beat,
                         std::max(1, beats)});
      }
      add_keyposes(*take, "dance-with-melody/" + name, std::string(1, type), spans, out);
    }
  }
  for (LabelledPose& p : out)
    if (p.figure.empty()) p.clip.clear();
  return out;
}

enum class Relevance { kSameFigure, kSameDance };

// Mean precision@10 over the queries that have at least one relevant pose to find.
// chance_out: the mean share of relevant poses among a query's candidates (a random ranking's precision).
double precision_at_10(const std::vector<LabelledPose>& poses, SearchVectorKind kind, Relevance relevance,
                       int* queries_out, double* chance_out) {
  const int dim = search_vector_size(kind);
  std::vector<float> block;
  for (const LabelledPose& p : poses) append_search_vector(kind, p.descriptor, block);
  const std::vector<float> weights = search_vector_weights(kind, PoseRegion::kWholeBody);
  double sum = 0, chance = 0;
  int queries = 0;
  for (std::size_t q = 0; q < poses.size(); ++q) {
    const LabelledPose& query = poses[q];
    auto excluded = [&](const LabelledPose& c) {
      return relevance == Relevance::kSameFigure ? c.clip == query.clip : c.take == query.take;
    };
    auto relevant = [&](const LabelledPose& c) {
      return relevance == Relevance::kSameFigure ? c.figure == query.figure : c.dance == query.dance;
    };
    if (relevance == Relevance::kSameFigure && query.figure.empty()) continue;
    // The candidates: every pose outside the query's own clip or take.
    std::vector<float> candidates;
    std::vector<int> index;
    int relevant_count = 0;
    for (std::size_t c = 0; c < poses.size(); ++c) {
      if (excluded(poses[c])) continue;
      candidates.insert(candidates.end(), block.begin() + c * dim, block.begin() + (c + 1) * dim);
      index.push_back(static_cast<int>(c));
      relevant_count += relevant(poses[c]) ? 1 : 0;
    }
    if (relevant_count == 0) continue;
    chance += static_cast<double>(relevant_count) / static_cast<double>(index.size());
    const std::vector<float> v = search_vector(kind, query.descriptor);
    const auto matches =
        nearest_vectors(candidates.data(), index.size(), dim, v.data(), nullptr, weights.data(), kTop);
    int hits = 0;
    for (const PoseMatch& m : matches) hits += relevant(poses[index[m.index]]) ? 1 : 0;
    sum += static_cast<double>(hits) / kTop;
    ++queries;
  }
  *queries_out = queries;
  *chance_out = queries ? chance / queries : 0;
  return queries ? sum / queries : 0;
}

struct Row {
  const char* name;
  const std::vector<LabelledPose>* poses;
  Relevance relevance;
  double positions = 0, relational = 0, chance = 0;
  int queries = 0;
};

class PoseSearchOnLabelledDances : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (testing::data_path("choreonet/movement_interval.csv").empty() ||
        testing::data_path("dance-with-melody/DANCE_C_2/skeletons.json").empty())
      return;
    choreonet_ = new std::vector<LabelledPose>(choreonet_poses());
    melody_ = new std::vector<LabelledPose>(dance_with_melody_poses());
    rows_ = new std::vector<Row>{{"ChoreoNet c3d, same figure", choreonet_, Relevance::kSameFigure},
                                 {"ChoreoNet c3d, same dance", choreonet_, Relevance::kSameDance},
                                 {"dance-with-melody, same figure", melody_, Relevance::kSameFigure},
                                 {"dance-with-melody, same dance", melody_, Relevance::kSameDance}};
    std::printf(
        "precision@10                     queries  chance  positions  relational   (keyposes: ChoreoNet "
        "%zu, dance-with-melody %zu)\n",
        choreonet_->size(), melody_->size());
    for (Row& r : *rows_) {
      int q = 0;
      double c = 0;
      r.positions =
          precision_at_10(*r.poses, SearchVectorKind::kPositions, r.relevance, &r.queries, &r.chance);
      r.relational = precision_at_10(*r.poses, SearchVectorKind::kRelational, r.relevance, &q, &c);
      std::printf("%-32s %7d  %6.3f  %9.3f  %10.3f\n", r.name, r.queries, r.chance, r.positions,
                  r.relational);
    }
  }
  void SetUp() override {
    KEYPOSE_REQUIRE_FILE(csv, "choreonet/movement_interval.csv");
    KEYPOSE_REQUIRE_FILE(skeletons, "dance-with-melody/DANCE_C_2/skeletons.json");
  }
  static const Row& row(int i) { return (*rows_)[static_cast<std::size_t>(i)]; }
  static inline std::vector<LabelledPose>* choreonet_ = nullptr;
  static inline std::vector<LabelledPose>* melody_ = nullptr;
  static inline std::vector<Row>* rows_ = nullptr;
};

TEST_F(PoseSearchOnLabelledDances, BothKindsFindTheSameFigureAndDanceAboveChance) {
  for (int i = 0; i < 4; ++i) {
    const Row& r = row(i);
    EXPECT_GT(r.queries, 50) << r.name;
    EXPECT_GT(r.positions, 1.5 * r.chance) << r.name;
    EXPECT_GT(r.relational, 1.5 * r.chance) << r.name;
  }
}

// The default kind (PoseSearchOptions) must not be measurably worse than the other over the four rows:
// relational features would become the default only by beating positions by more than 0.01 on the mean.
TEST_F(PoseSearchOnLabelledDances, DefaultKindIsNoWorseThanTheOtherOnTheMeanPrecision) {
  double positions = 0, relational = 0;
  for (int i = 0; i < 4; ++i) {
    positions += row(i).positions / 4;
    relational += row(i).relational / 4;
  }
  std::printf("mean precision@10: positions %.4f, relational %.4f (default %s)\n", positions, relational,
              search_vector_kind_name(PoseSearchOptions{}.kind));
  const double by_default = PoseSearchOptions{}.kind == SearchVectorKind::kPositions ? positions : relational;
  EXPECT_GE(by_default, std::max(positions, relational) - 0.01);
}

// Pins (measured 2026-12-25, energy keyposes on the labelled beats, whole body, no mirror): a change of the
// descriptor, the keyposes or the search that loses precision shows here. Values printed above.
TEST_F(PoseSearchOnLabelledDances, PinPrecisionAt10PerRowAndKind) {
  const double pinned[4][2] = {{0.134, 0.123}, {0.704, 0.721}, {0.290, 0.277}, {0.658, 0.662}};
  for (int i = 0; i < 4; ++i) {
    std::printf("pin %-32s positions %.3f (pinned %.3f)  relational %.3f (pinned %.3f)\n", row(i).name,
                row(i).positions, pinned[i][0], row(i).relational, pinned[i][1]);
    EXPECT_GE(row(i).positions, pinned[i][0] - 0.02) << row(i).name;
    EXPECT_GE(row(i).relational, pinned[i][1] - 0.02) << row(i).name;
  }
}

}  // namespace
}  // namespace keypose
