// Style recognition (dissertation chapter 4) on the dance-with-melody sequences (../shared/data/
// dance-with-melody, 25 fps, time-warped onto the music span). ChoreoNet's choreography/<type>.json gives
// each dance's figure sequence with beat counts; spread evenly over the span (as test_compare_prototypes_real
// does) they mark every figure instance, which is one segment: task = figure id, person = the sequence (the
// performers are not stated, so a sequence stands in for one). Three protocols per dance type:
//  - task only (as test_recognize_on_choreonet): figures danced in two or more sequences, the first instance
//    in the first such sequence trains a one-"person" tensor, every instance in the other sequences probes;
//  - complete grid: the sequences and the figures they all dance that give the most (sequence, figure)
//    cells; the first instance per cell trains, the figure's further instances in that sequence probe the
//    task and the person;
//  - the same grid with each sequence held out in turn: its instances of the grid's figures probe the task
//    on a "performer" the tensor has not seen.
// The core's recognize_segments runs each protocol. Prints the table; the pins assert what was measured when
// written, less a margin.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/body/prepare_body_motion.h"
#include "core/io/read_take.h"
#include "core/style/recognize_segments.h"
#include "support/test_data.h"

namespace keypose {
namespace {

struct FigureInstance {
  std::string figure;                  // "C-26" of the movement "C-26-1"
  int start_frame = 0, end_frame = 0;  // 25 fps frames of the skeletons; end = the next figure's first frame
};

struct Sequence {
  MatrixRX positions;  // prepared body motion, #frames by 3·33
  std::vector<FigureInstance> figures;
};

// Every dance of choreography/<type>.json whose skeletons are in the snapshot, by name.
std::map<std::string, Sequence> read_sequences(char type) {
  std::map<std::string, Sequence> out;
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
    auto motion = prepare_body_motion(*take);
    EXPECT_TRUE(motion.ok()) << name << ": " << motion.error().message;
    if (!motion.ok()) continue;
    Sequence sequence{motion->positions.cast<double>(), {}};
    const auto& movements = dance.at("movements");
    const auto& durations = dance.at("durations");
    int total_beats = 0;
    for (const auto& d : durations) total_beats += d.get<int>();
    const double span = dance.at("end_pos").get<double>() - dance.at("start_pos").get<double>();
    const double frames_per_beat = span / total_beats;
    const int last_frame = static_cast<int>(sequence.positions.rows()) - 1;
    int beat = 0;
    for (size_t m = 0; m < movements.size(); ++m) {
      const std::string movement = movements[m].get<std::string>();
      const int start = static_cast<int>(std::lround(beat * frames_per_beat));
      beat += durations[m].get<int>();
      const int end = std::min(last_frame, static_cast<int>(std::lround(beat * frames_per_beat)));
      // "HOLD" and the like are no figure; their beats still count.
      if (std::count(movement.begin(), movement.end(), '-') != 2 || end - start < 2) continue;
      sequence.figures.push_back({movement.substr(0, movement.rfind('-')), start, end});
    }
    out.emplace(name, std::move(sequence));
  }
  return out;
}

StyleSample sample_of(const Sequence& s, const FigureInstance& f, const std::string& person) {
  auto v = style_vector(s.positions, f.start_frame, f.end_frame);
  EXPECT_TRUE(v.ok()) << person << " " << f.figure << ": " << v.error().message;
  return {v.ok() ? *v : Eigen::VectorXd(), person, f.figure};
}

struct Score {
  size_t tasks = 0, people = 0, probes = 0;
  int task_correct = 0, task_nn = 0, person_correct = 0, person_nn = 0;
  double rate(int n) const { return probes ? static_cast<double>(n) / probes : 0; }
};

// train builds the tensor, probes are recognised as tasks (and, when people, as persons).
Score evaluate(const std::vector<StyleSample>& train, const std::vector<StyleSample>& probes, bool people) {
  std::vector<StyleSegment> segments;
  for (const auto* samples : {&train, &probes})
    for (const StyleSample& s : *samples) {
      StyleSegment segment;
      segment.task = s.task;
      segment.person = s.person;
      segment.role = samples == &train ? SegmentRole::kTrain : SegmentRole::kProbe;
      segment.vector = s.vector;
      segments.push_back(std::move(segment));
    }
  StyleOptions options;
  options.recognize_people = people;
  Score score;
  auto r = recognize_segments(std::move(segments), options);
  EXPECT_TRUE(r.ok()) << r.error().message;
  if (!r.ok()) return score;
  score.tasks = r->model.tasks.size();
  score.people = r->model.people.size();
  score.probes = r->task->probes;
  score.task_correct = r->task->correct;
  score.task_nn = r->task->nearest_neighbour_correct;
  if (people) {
    score.person_correct = r->person->correct;
    score.person_nn = r->person->nearest_neighbour_correct;
  }
  return score;
}

// Task only: one-person tensor of the figures danced in ≥ 2 sequences, probed from the other sequences.
Score task_only(const std::map<std::string, Sequence>& sequences) {
  std::map<std::string, std::set<std::string>> danced_in;  // figure → sequences
  for (const auto& [name, s] : sequences)
    for (const FigureInstance& f : s.figures) danced_in[f.figure].insert(name);
  std::map<std::string, std::string> trained_from;  // figure → the sequence of its training instance
  std::vector<StyleSample> train, probes;
  for (const auto& [name, s] : sequences)
    for (const FigureInstance& f : s.figures) {
      if (danced_in[f.figure].size() < 2) continue;
      auto [at, first] = trained_from.emplace(f.figure, name);
      if (first)
        train.push_back(sample_of(s, f, "dancer"));
      else if (at->second != name)
        probes.push_back(sample_of(s, f, "dancer"));
    }
  if (train.size() < 2 || probes.empty()) return {};
  return evaluate(train, probes, false);
}

// Complete grid: the subset of sequences (≥ 2) and the figures every one of them dances (≥ 2) with the most
// cells, ties to more sequences; first instance per cell trains, the cell's later instances probe.
// held_out: the same grid with one sequence left out in turn, every instance of the grid's figures in it a
// probe of the task (a performer the tensor has not seen), summed over the folds.
Score complete_grid(const std::map<std::string, Sequence>& sequences, std::string* description,
                    Score* held_out) {
  std::vector<std::string> names;
  std::vector<std::set<std::string>> figures;
  for (const auto& [name, s] : sequences) {
    names.push_back(name);
    figures.emplace_back();
    for (const FigureInstance& f : s.figures) figures.back().insert(f.figure);
  }
  const int n = static_cast<int>(names.size());
  unsigned best = 0;
  std::set<std::string> best_figures;
  size_t best_cells = 0;
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    const int count = __builtin_popcount(mask);
    if (count < 2) continue;
    std::set<std::string> common;
    bool started = false;
    for (int i = 0; i < n; ++i) {
      if (!(mask & (1u << i))) continue;
      if (!started) {
        common = figures[i];
        started = true;
        continue;
      }
      std::set<std::string> kept;
      for (const std::string& f : common)
        if (figures[i].count(f)) kept.insert(f);
      common = kept;
    }
    const size_t cells = common.size() * count;
    if (common.size() < 2) continue;
    if (cells > best_cells || (cells == best_cells && count > __builtin_popcount(best))) {
      best = mask;
      best_cells = cells;
      best_figures = common;
    }
  }
  if (!best) return {};
  std::vector<StyleSample> train, probes;
  *description = "";
  for (int i = 0; i < n; ++i) {
    if (!(best & (1u << i))) continue;
    *description += (description->empty() ? "" : " ") + names[i].substr(6);
    std::set<std::string> seen;
    const Sequence& s = sequences.at(names[i]);
    for (const FigureInstance& f : s.figures) {
      if (!best_figures.count(f.figure)) continue;
      (seen.insert(f.figure).second ? train : probes).push_back(sample_of(s, f, names[i]));
    }
  }
  for (int out = 0; out < n; ++out) {
    if (!(best & (1u << out))) continue;
    std::vector<StyleSample> fold_train, fold_probes;
    for (int i = 0; i < n; ++i) {
      if (!(best & (1u << i))) continue;
      std::set<std::string> seen;
      const Sequence& s = sequences.at(names[i]);
      for (const FigureInstance& f : s.figures)
        if (best_figures.count(f.figure) && (i == out || seen.insert(f.figure).second))
          (i == out ? fold_probes : fold_train).push_back(sample_of(s, f, names[i]));
    }
    const Score fold = evaluate(fold_train, fold_probes, false);
    held_out->tasks = fold.tasks;
    held_out->people = fold.people;
    held_out->probes += fold.probes;
    held_out->task_correct += fold.task_correct;
    held_out->task_nn += fold.task_nn;
  }
  if (probes.empty()) return {};
  return evaluate(train, probes, true);
}

void print_row(char type, const std::string& protocol, const Score& s, bool people) {
  const double task_chance = s.tasks ? 100.0 / s.tasks : 0, person_chance = s.people ? 100.0 / s.people : 0;
  std::printf("| %c | %s | %zu | %zu | %zu | %d | %.1f %% | %.1f %% | %.1f %% |", type, protocol.c_str(),
              s.tasks, s.people, s.probes, s.task_correct, 100 * s.rate(s.task_correct),
              100 * s.rate(s.task_nn), task_chance);
  if (people)
    std::printf(" %d | %.1f %% | %.1f %% | %.1f %% |\n", s.person_correct, 100 * s.rate(s.person_correct),
                100 * s.rate(s.person_nn), person_chance);
  else
    std::printf(" - | - | - | - |\n");
}

struct Protocols {
  std::map<char, Score> task, grid, held_out;
};

// Every protocol on every dance type, the table printed once.
const Protocols& protocols() {
  static const Protocols p = [] {
    Protocols out;
    std::printf(
        "| dance | protocol | tasks | people | probes | task correct | task acc | task NN acc | task chance "
        "| "
        "person correct | person acc | person NN acc | person chance |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (char type : {'C', 'R', 'T', 'W'}) {
      const auto sequences = read_sequences(type);
      out.task[type] = task_only(sequences);
      print_row(type, "task only", out.task[type], false);
      std::string grid_sequences;
      out.grid[type] = complete_grid(sequences, &grid_sequences, &out.held_out[type]);
      if (out.grid[type].probes) print_row(type, "grid " + grid_sequences, out.grid[type], true);
      if (out.held_out[type].probes)
        print_row(type, "grid, one sequence held out", out.held_out[type], false);
    }
    return out;
  }();
  return p;
}

TEST(RecognizeOnDanceWithMelody, FigureAsTaskAccuracyPin) {
  KEYPOSE_REQUIRE_FILE(skeletons, "dance-with-melody/DANCE_C_2/skeletons.json");
  KEYPOSE_REQUIRE_FILE(choreography, "choreonet/choreography/C.json");
  const Protocols& p = protocols();
  auto task = p.task, grid = p.grid, held_out = p.held_out;
  // Measured when written (margins below): task only C 50/85, R 39/58, W 57/72 (tensor about the nearest
  // neighbour's 51, 42, 57); T_5 is the only tango sequence, so no figure is danced twice.
  EXPECT_EQ(task['C'].probes, 85u);
  EXPECT_EQ(task['R'].probes, 58u);
  EXPECT_EQ(task['W'].probes, 72u);
  EXPECT_EQ(task['T'].probes, 0u);
  EXPECT_GE(task['C'].rate(task['C'].task_correct), 0.50);
  EXPECT_GE(task['R'].rate(task['R'].task_correct), 0.58);
  EXPECT_GE(task['W'].rate(task['W'].task_correct), 0.70);
  // Grid (probes: a figure's later instances in the sequence that trained it): tasks C 9/11, R 19/20, W 8/11.
  EXPECT_GE(grid['C'].rate(grid['C'].task_correct), 0.6);
  EXPECT_GE(grid['R'].rate(grid['R'].task_correct), 0.85);
  EXPECT_GE(grid['W'].rate(grid['W'].task_correct), 0.55);
  // One sequence held out (a performer the tensor has not seen): tasks C 35/47, R 31/36, W 32/38.
  EXPECT_EQ(held_out['C'].probes, 47u);
  EXPECT_GE(held_out['C'].rate(held_out['C'].task_correct), 0.65);
  EXPECT_GE(held_out['R'].rate(held_out['R'].task_correct), 0.75);
  EXPECT_GE(held_out['W'].rate(held_out['W'].task_correct), 0.75);
}

TEST(RecognizeOnDanceWithMelody, SequenceAsPersonAboveChanceOnlyInRumbaPin) {
  KEYPOSE_REQUIRE_FILE(skeletons, "dance-with-melody/DANCE_C_2/skeletons.json");
  KEYPOSE_REQUIRE_FILE(choreography, "choreonet/choreography/C.json");
  auto grid = protocols().grid;
  // Measured when written: the sequence is recognised in rumba (16/20, chance 1/2), not above chance in
  // cha-cha (3/11, chance 1/3) nor waltz (1/11, chance 1/3): the sequences are not told apart by their style.
  EXPECT_GE(grid['R'].rate(grid['R'].person_correct), 0.65);
  for (char type : {'C', 'W'})
    EXPECT_LT(grid[type].rate(grid[type].person_correct), 1.0 / grid[type].people + 0.1) << type;
}

}  // namespace
}  // namespace keypose
