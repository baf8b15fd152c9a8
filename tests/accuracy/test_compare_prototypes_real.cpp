// Real data: the low-dimensional motion experiment of dissertation 3.4-3.5 (keypose-based vs uniformly
// sampled eigen prototypes). Performers: the dance-with-melody cha-cha and rumba sequences (one instance of
// one figure per sequence; whole sequences, which find_cycle refuses as cycles), the instances of ChoreoNet's
// tango figure T-3 that hold a keypose, and the CMU salsa couple. Beats from the data's own annotations (the
// choreography's beat counts over the music span, the figures' beat counts), from the lead's motion for the
// salsa (no music). Asserted: what the method guarantees for any data (ρ, exact rebuilding of the training
// poses, nested subspaces, the all-frames PCA as the squared-error bound) and what these data show, including
// where the keypose prototype is not better. The printed tables are the numbers of the README's real-data
// section.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/body/body_model.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/read_take.h"
#include "core/keypose/compute_energy.h"
#include "core/keypose/extract_keyposes.h"
#include "core/lowdim/compare_prototypes.h"
#include "core/lowdim/reconstruct_motion.h"
#include "core/lowdim/reconstruction_error.h"
#include "core/lowdim/sample_poses.h"
#include "core/rhythm/beats_from_motion.h"
#include "support/test_data.h"

namespace keypose {
namespace {

// count + 1 beats, `period_s` apart from `first_s`.
BeatGrid even_beats(double first_s, double period_s, int count) {
  BeatGrid grid;
  for (int k = 0; k <= count; ++k) grid.times_s.push_back(first_s + k * period_s);
  grid.confidence.assign(grid.times_s.size(), 1.0);
  grid.tempo_bpm = 60 / period_s;
  grid.source = BeatSource::kFile;
  return grid;
}

// The keyposes (frames, increasing, unique) of a body motion with its beats, by the energy method or the
// optimal selection with as many keyposes.
std::vector<int> keypose_frames_of(const BodyMotion& motion, const BeatGrid& beats,
                                   KeyposeMethod method = KeyposeMethod::kEnergy) {
  KeyposeOptions options;
  options.method = method;
  auto extracted = extract_keyposes(motion, beats, options);
  EXPECT_TRUE(extracted.ok()) << extracted.error().message;
  std::vector<int> frames;
  if (!extracted.ok()) return frames;
  for (const Keypose& k : extracted->keyposes) frames.push_back(k.frame);
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

Result<BodyMotion> read_motion(const std::string& path, const std::string& companion = "") {
  const auto bytes = testing::read_bytes(path);
  const auto companion_bytes =
      companion.empty() ? std::vector<std::uint8_t>{} : testing::read_bytes(companion);
  auto take = read_take(bytes, path, companion_bytes);
  if (!take) return take.error();
  return prepare_body_motion(*take);
}

// Dance with melody: DANCE_<type>_<id>/skeletons.json (25 fps, the music span start_pos..end_pos). The beat
// grid is ChoreoNet's choreography/<type>.json for the same dance: its figures' beat counts spread evenly
// over the span (the sequences were time-warped onto it, so the motion's first frame is the span's first
// beat). With `figure` ("C-26"), each take's cycle is that figure's first instance (a take without it is left
// out): one cycle of the same figure per sequence, as the method takes one cycle of one dance per person.
// Without it, find_cycle picks the cycle from the keyposes (as `keypose lowdim` does).
constexpr double kMelodyFps = 25;

std::vector<LowDimTake> dance_with_melody(char type, const std::vector<int>& ids,
                                          const std::string& figure = "",
                                          KeyposeMethod method = KeyposeMethod::kEnergy) {
  std::vector<LowDimTake> takes;
  const std::string choreography =
      testing::data_path(std::string("choreonet/choreography/") + type + ".json");
  EXPECT_FALSE(choreography.empty());
  const auto text = testing::read_bytes(choreography);
  const nlohmann::json dances = nlohmann::json::parse(text.begin(), text.end());
  for (int id : ids) {
    const std::string name = std::string("DANCE_") + type + "_" + std::to_string(id);
    const std::string path = testing::data_path("dance-with-melody/" + name + "/skeletons.json");
    if (path.empty()) continue;
    std::vector<std::pair<std::string, int>> movements;  // figure id, beats
    double span_frames = 0;
    for (const auto& d : dances)
      if (d.at("name") == name) {
        for (size_t m = 0; m < d.at("movements").size(); ++m)
          movements.emplace_back(d.at("movements")[m].get<std::string>(), d.at("durations")[m].get<int>());
        span_frames = d.at("end_pos").get<double>() - d.at("start_pos").get<double>();
      }
    int beats = 0;
    std::optional<CycleRange> cycle;
    for (const auto& [movement, count] : movements) {
      if (!figure.empty() && !cycle && movement.rfind(figure + "-", 0) == 0)
        cycle = CycleRange{beats, beats + count};  // in beats for now
      beats += count;
    }
    EXPECT_GT(beats, 0) << name << " is not in " << choreography;
    if (beats == 0 || (!figure.empty() && !cycle)) continue;
    auto motion = read_motion(path);
    EXPECT_TRUE(motion.ok()) << name << ": " << motion.error().message;
    if (!motion.ok()) continue;
    const double frames_per_beat = span_frames / beats;
    if (cycle)
      cycle = CycleRange{static_cast<int>(std::lround(cycle->start_frame * frames_per_beat)),
                         static_cast<int>(std::lround(cycle->end_frame * frames_per_beat))};
    const BeatGrid grid = even_beats(0, frames_per_beat / kMelodyFps, beats);
    takes.push_back(
        {name, motion->positions.cast<double>(), keypose_frames_of(*motion, grid, method), cycle});
  }
  return takes;
}

struct FigureClip {
  std::string file, tag;
  double start_frame = 0, end_frame = 0;
  int beats = 0;
};

std::vector<FigureClip> read_figure_clips(const std::string& csv) {
  const auto bytes = testing::read_bytes(csv);
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  std::vector<FigureClip> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    // Rows without a figure (NIL) or a beat count (T-0-0 in 17) give no beats; lines end in CR LF.
    if (f.size() < 7 || f[1] == "NIL" || f[6].find_first_of("0123456789") == std::string::npos) continue;
    out.push_back({f[0], f[1], std::stod(f[4]), std::stod(f[5]), std::stoi(f[6])});
  }
  return out;
}

// ChoreoNet: every instance of one figure in movement_interval.csv (80 Hz frames of the raw C3D) as one
// performer's cycle. Keyposes are extracted over the whole take with the beat grid of all its labelled
// figures (each figure's span over its number of beats).
std::vector<LowDimTake> choreonet_figure(const std::string& figure,
                                         KeyposeMethod method = KeyposeMethod::kEnergy) {
  std::vector<LowDimTake> takes;
  const std::vector<FigureClip> clips =
      read_figure_clips(testing::data_path("choreonet/movement_interval.csv"));
  std::map<std::string, std::pair<BodyMotion, std::vector<int>>> analysed;  // file → motion, keyposes
  for (const FigureClip& clip : clips) {
    if (clip.tag.rfind(figure + "-", 0) != 0) continue;
    const std::string path = testing::data_path("choreonet/c3d/" + clip.file + ".c3d");
    if (path.empty()) continue;
    if (!analysed.count(clip.file)) {
      auto motion = read_motion(path);
      EXPECT_TRUE(motion.ok()) << clip.file << ": " << motion.error().message;
      if (!motion.ok()) continue;
      BeatGrid grid;
      for (const FigureClip& c : clips) {
        if (c.file != clip.file) continue;
        const double period = (c.end_frame - c.start_frame) / c.beats;
        for (int k = 0; k <= c.beats; ++k) grid.times_s.push_back((c.start_frame + k * period) / motion->fps);
      }
      std::sort(grid.times_s.begin(), grid.times_s.end());
      std::vector<double> unique;  // a figure's last beat is the next one's first
      for (double t : grid.times_s)
        if (unique.empty() || t - unique.back() > 0.1) unique.push_back(t);
      grid.times_s = unique;
      grid.confidence.assign(unique.size(), 1.0);
      grid.source = BeatSource::kFile;
      std::vector<int> keyposes = keypose_frames_of(*motion, grid, method);
      analysed[clip.file] = {std::move(motion).value(), std::move(keyposes)};
    }
    const auto& [motion, keyposes] = analysed[clip.file];
    const int start = static_cast<int>(std::ceil(clip.start_frame));
    const int end = std::min(static_cast<int>(std::floor(clip.end_frame)), int(motion.positions.rows()));
    const CycleRange cycle{start, end};
    if (keypose_frames_in_cycle(keyposes, cycle).empty()) {  // compare_prototypes needs a keypose per cycle
      std::printf("%s:%s (frames %d..%d) holds no keypose: left out\n", clip.file.c_str(), clip.tag.c_str(),
                  start, end);
      continue;
    }
    takes.push_back({clip.file + ":" + clip.tag, motion.positions.cast<double>(), keyposes, cycle});
  }
  return takes;
}

// The CMU salsa couple (60 lead, 61 follow, one take, 120 fps, no music). Beats from the lead's motion for
// both: the couple dances to one beat, and the follower's energy alone gives the tempo estimator no
// periodicity ("estimate_tempo: the curve has no positive periodicity").
std::vector<LowDimTake> cmu_salsa(KeyposeMethod method = KeyposeMethod::kEnergy) {
  std::vector<LowDimTake> takes;
  std::optional<BeatGrid> lead_beats;
  for (const char* subject : {"60", "61"}) {
    const std::string amc = testing::data_path(std::string("cmu-amc/") + subject + "_12.amc");
    const std::string asf = testing::data_path(std::string("cmu-amc/") + subject + ".asf");
    if (amc.empty() || asf.empty()) continue;
    auto motion = read_motion(amc, asf);
    EXPECT_TRUE(motion.ok()) << subject << ": " << motion.error().message;
    if (!motion.ok()) continue;
    if (!lead_beats) {
      auto energy = compute_energy(*motion);
      EXPECT_TRUE(energy.ok());
      if (!energy.ok()) continue;
      auto beats = beats_from_motion(*energy);
      EXPECT_TRUE(beats.ok()) << beats.error().message;
      if (!beats.ok()) continue;
      lead_beats = *beats;
    }
    // The whole take as the cycle: find_cycle finds no repeat in it (its best period scores near 1).
    takes.push_back({std::string(subject) + "_12", motion->positions.cast<double>(),
                     keypose_frames_of(*motion, *lead_beats, method),
                     CycleRange{0, static_cast<int>(motion->positions.rows())}});
  }
  return takes;
}
const char* approach_name(PrototypeApproach a) {
  return a == PrototypeApproach::kJoint ? "1" : "2";
}

void print_comparison(const std::string& title, const PrototypeComparison& c) {
  std::printf("== %s, approach %s\n", title.c_str(), approach_name(c.approach));
  std::printf("rho keypose:");
  for (double r : c.rho_keypose) std::printf(" %.4f", r);
  std::printf("\nrho uniform:");
  for (double r : c.rho_uniform) std::printf(" %.4f", r);
  std::printf("\n%-24s %5s %4s %5s %4s", "take", "cycle", "per", "score", "kp");
  for (int k = 1; k <= c.max_dims; ++k) std::printf("   K'=%d kp/uni (m)", k);
  std::printf("\n");
  for (const TakeComparison& t : c.takes) {
    std::printf("%-24s %5d %4d %5.2f %4zu", t.name.c_str(), t.cycle.frame_count(), t.cycle_period,
                t.cycle_score, t.keypose_frames.size());
    for (const DimsErrors& e : t.by_dims)
      std::printf("  %7.1f /%7.1f", e.keypose.end_effector_accumulated_mm / 1000,
                  e.uniform.end_effector_accumulated_mm / 1000);
    std::printf("\n");
  }
  std::printf("%-46s", "total");
  for (int k = 0; k < c.max_dims; ++k)
    std::printf("  %7.1f /%7.1f", c.keypose_total_mm[k] / 1000, c.uniform_total_mm[k] / 1000);
  std::printf("\n%-46s", "uniform - keypose, % of uniform");
  for (int k = 0; k < c.max_dims; ++k)
    std::printf("  %15.1f", 100 * (c.uniform_total_mm[k] - c.keypose_total_mm[k]) / c.uniform_total_mm[k]);
  std::printf("\n");
}

Result<PrototypeComparison> compare(const std::vector<LowDimTake>& takes, PrototypeApproach approach,
                                    double phase = 0.5,
                                    NormalizeFrame frame = NormalizeFrame::kSegmentStart) {
  LowDimOptions options;
  options.normalize.frame = frame;
  options.approach = approach;
  options.max_dims = 6;
  options.uniform_phase = phase;
  return compare_prototypes(takes, options);
}

// What holds for any data by construction (eqs 3.5-3.10): ρ of both prototypes is non-decreasing and ends
// at 1; each prototype rebuilds its own training poses exactly with all its components; adding a dimension
// never moves a rebuilt pose further from the original (orthogonal projection on nested subspaces).
void expect_method_invariants(const PrototypeComparison& c) {
  for (const EigenPrototype* p : {&c.keypose_prototype, &c.uniform_prototype}) {
    const std::vector<double> rho = explained_variance(*p);
    ASSERT_FALSE(rho.empty());
    for (size_t k = 1; k < rho.size(); ++k) EXPECT_GE(rho[k], rho[k - 1] - 1e-12) << "K' = " << k + 1;
    EXPECT_DOUBLE_EQ(rho.back(), 1.0);
    EXPECT_GT(rho.front(), 0.0);
  }
  for (const TakeComparison& t : c.takes) {
    const int first = t.cycle.start_frame;
    const MatrixRX keyposes = gather_poses(t.normalized, t.keypose_frames, first);
    const MatrixRX uniform = gather_poses(t.normalized, t.uniform_frames, first);
    auto k = reconstruct_motion(c.keypose_prototype, keyposes, c.keypose_prototype.max_dims());
    auto u = reconstruct_motion(c.uniform_prototype, uniform, c.uniform_prototype.max_dims());
    ASSERT_TRUE(k.ok() && u.ok());
    EXPECT_LT((k->rebuilt - keyposes).cwiseAbs().maxCoeff(), 1e-9) << t.name;
    EXPECT_LT((u->rebuilt - uniform).cwiseAbs().maxCoeff(), 1e-9) << t.name;
    double previous = INFINITY;
    for (int dims = 1; dims <= c.max_dims; ++dims) {
      auto r = reconstruct_motion(c.keypose_prototype, t.normalized, dims);
      ASSERT_TRUE(r.ok());
      const double residual = (r->rebuilt - t.normalized).squaredNorm();
      EXPECT_LE(residual, previous * (1 + 1e-12)) << t.name << " K' = " << dims;
      previous = residual;
    }
  }
}

// Σ over the takes' cycles of the squared distance between rebuilt and normalised poses (every coordinate),
// and of the end-effector error (mm), with K' = dims components of `prototype`.
struct Residual {
  double squared = 0;
  double end_effector_mm = 0;
};
Residual residual_of(const EigenPrototype& prototype, const PrototypeComparison& c, int dims) {
  Residual out;
  for (const TakeComparison& t : c.takes) {
    auto r = reconstruct_motion(prototype, t.normalized, dims);
    EXPECT_TRUE(r.ok());
    if (!r.ok()) continue;
    out.squared += (r->rebuilt - t.normalized).squaredNorm();
    auto e = reconstruction_error(t.normalized, r->rebuilt);
    EXPECT_TRUE(e.ok());
    if (e.ok()) out.end_effector_mm += e->end_effector_accumulated_mm;
  }
  return out;
}

// The reference neither prototype can beat in squared error: the PCA of every frame of the cycles (the best
// affine K'-dimensional subspace for those frames; per axis in approach 2). Prints it beside the two
// prototypes and checks that it is the lower bound, then returns the all-frames prototype.
EigenPrototype expect_all_frames_bound(const PrototypeComparison& c) {
  Eigen::Index rows = 0;
  for (const TakeComparison& t : c.takes) rows += t.normalized.rows();
  MatrixRX all(rows, 3 * kBodyMarkerCount);
  rows = 0;
  for (const TakeComparison& t : c.takes) {
    all.middleRows(rows, t.normalized.rows()) = t.normalized;
    rows += t.normalized.rows();
  }
  auto best = build_eigen_prototype(all, c.approach);
  EXPECT_TRUE(best.ok());
  if (!best.ok()) return {};
  std::printf("%-46s", "all-frames PCA (bound), end effector m");
  for (int dims = 1; dims <= c.max_dims; ++dims) {
    const Residual b = residual_of(*best, c, dims);
    const Residual k = residual_of(c.keypose_prototype, c, dims);
    const Residual u = residual_of(c.uniform_prototype, c, dims);
    EXPECT_LE(b.squared, k.squared * (1 + 1e-9)) << "K' = " << dims;
    EXPECT_LE(b.squared, u.squared * (1 + 1e-9)) << "K' = " << dims;
    std::printf("  %15.1f", b.end_effector_mm / 1000);
  }
  std::printf("\n%-40s", "squared residual m^2 kp/uni/all");
  for (int dims = 1; dims <= c.max_dims; ++dims)
    std::printf("  %.0f/%.0f/%.0f", residual_of(c.keypose_prototype, c, dims).squared,
                residual_of(c.uniform_prototype, c, dims).squared, residual_of(*best, c, dims).squared);
  std::printf("\n");
  return *best;
}

// The uniform grid's phase moves the baseline: its end-effector error at K' = 3 for phases 0, 1/8, ... 7/8
// of the interval, beside the keypose prototype's (which does not depend on it).
void print_phase_sweep(const std::vector<LowDimTake>& takes, PrototypeApproach approach,
                       NormalizeFrame frame) {
  std::printf("phase sweep, approach %s, K'=3 total end effector m:", approach_name(approach));
  for (int i = 0; i < 8; ++i) {
    auto c = compare(takes, approach, i / 8.0, frame);
    ASSERT_TRUE(c.ok());
    if (i == 0) std::printf(" kp %.1f | uni", c->keypose_total_mm[2] / 1000);
    std::printf(" %.1f", c->uniform_total_mm[2] / 1000);
  }
  std::printf("\n");
}

// Runs both approaches on `takes`, prints the tables, checks the invariants: [approach 1, approach 2] with
// the method's normalisation (travel and turning within the cycle kept), then the same with each frame in its
// own body frame (posture only, `keypose lowdim --posture-only`).
struct Experiment {
  std::vector<PrototypeComparison> method, posture;
};

Experiment run_experiment(const std::string& title, const std::vector<LowDimTake>& takes) {
  Experiment out;
  for (auto frame : {NormalizeFrame::kSegmentStart, NormalizeFrame::kEachFrame})
    for (auto approach : {PrototypeApproach::kJoint, PrototypeApproach::kPerAxis}) {
      auto c = compare(takes, approach, 0.5, frame);
      EXPECT_TRUE(c.ok()) << c.error().message;
      if (!c.ok()) return {};
      print_comparison(title + (frame == NormalizeFrame::kEachFrame ? ", posture only" : ""), *c);
      expect_method_invariants(*c);
      expect_all_frames_bound(*c);
      print_phase_sweep(takes, approach, frame);
      (frame == NormalizeFrame::kEachFrame ? out.posture : out.method).push_back(std::move(c).value());
    }
  return out;
}

// (uniform - keypose) / uniform of the total end-effector error at K' = dims: positive where the keypose
// prototype rebuilds the cycles better (the method's "4 %" and "13 %").
double keypose_gain(const PrototypeComparison& c, int dims) {
  return (c.uniform_total_mm[dims - 1] - c.keypose_total_mm[dims - 1]) / c.uniform_total_mm[dims - 1];
}

double squared_residual(const PrototypeComparison& c, bool keypose, int dims) {
  return residual_of(keypose ? c.keypose_prototype : c.uniform_prototype, c, dims).squared;
}

// What the figure-marked cycles show under the method's normalisation (same figure, one instance per
// sequence): the method's variance finding holds, its error finding does not.
void expect_figure_findings(const Experiment& e) {
  for (const PrototypeComparison& c : e.method) {
    SCOPED_TRACE(std::string("approach ") + approach_name(c.approach));
    // Figs 3.6, 3.11-3.13: the keypose prototype's first three components cover more of its variance.
    EXPECT_GT(c.rho_keypose[2], c.rho_uniform[2]);
    // That says how concentrated the few extreme keyposes are, not how well the in-between poses are rebuilt:
    // the uniform poses are a sample of the cycle's frames, so their subspace is nearer the frames' own PCA
    // (the squared-error optimum) than the keyposes' is.
    EXPECT_LT(squared_residual(c, false, 3), squared_residual(c, true, 3));
  }
  // Approach 1, K' = 3: a tie within 5 % (the method: keyposes 4 % better).
  EXPECT_LT(std::abs(keypose_gain(e.method[0], 3)), 0.05) << keypose_gain(e.method[0], 3);
  // Approach 2, K' = 3: the uniform prototype rebuilds better by more than 5 % (measured 11-22 % on the
  // three figure sets; the method: keyposes 13 % better, for every performer).
  EXPECT_LT(keypose_gain(e.method[1], 3), -0.05) << keypose_gain(e.method[1], 3);
}

TEST(ComparePrototypesReal, DanceWithMelodyChaChaFigure) {
  KEYPOSE_REQUIRE_FILE(skeletons, "dance-with-melody/DANCE_C_2/skeletons.json");
  KEYPOSE_REQUIRE_FILE(choreography, "choreonet/choreography/C.json");
  const auto takes = dance_with_melody('C', {2, 4, 6, 7, 8}, "C-26");
  ASSERT_EQ(takes.size(), 5u);
  const auto c = run_experiment("dance-with-melody cha-cha, figure C-26", takes);
  ASSERT_EQ(c.method.size(), 2u);
  ASSERT_EQ(c.posture.size(), 2u);
  expect_figure_findings(c);
  // Posture only, approach 2: the uniform prototype is far better (the keypose one: 4-6 keyposes per cycle).
  EXPECT_LT(keypose_gain(c.posture[1], 3), -0.3);
}

TEST(ComparePrototypesReal, DanceWithMelodyRumbaFigure) {
  KEYPOSE_REQUIRE_FILE(skeletons, "dance-with-melody/DANCE_R_3/skeletons.json");
  KEYPOSE_REQUIRE_FILE(choreography, "choreonet/choreography/R.json");
  const auto takes = dance_with_melody('R', {2, 3, 4, 5}, "R-19");
  ASSERT_EQ(takes.size(), 3u);  // DANCE_R_2 does not dance R-19
  const auto c = run_experiment("dance-with-melody rumba, figure R-19", takes);
  ASSERT_EQ(c.method.size(), 2u);
  ASSERT_EQ(c.posture.size(), 2u);
  expect_figure_findings(c);
  // The one set where the method's finding holds: posture only (travel and turning removed), approach 1,
  // the keypose prototype rebuilds the three sequences better at every K' = 1..6.
  for (int dims = 1; dims <= c.posture[0].max_dims; ++dims)
    EXPECT_GT(keypose_gain(c.posture[0], dims), 0) << "K' = " << dims;
  EXPECT_GT(keypose_gain(c.posture[1], 3), 0);  // and approach 2 at K' = 3 (not at K' >= 4)
}

// Whole dance-with-melody sequences do not repeat: find_cycle refuses them (and asks for a marked cycle);
// compare_prototypes then takes each one's keypose excerpt (the one rule,
// LowDimOptions::excerpt_without_cycle), and refuses only when that rule is switched off. Printed: the score
// each would have had.
TEST(ComparePrototypesReal, DanceWithMelodyWholeSequencesAreRefusedAsCyclesAndGetTheExcerpt) {
  KEYPOSE_REQUIRE_FILE(skeletons, "dance-with-melody/DANCE_C_2/skeletons.json");
  KEYPOSE_REQUIRE_FILE(choreography, "choreonet/choreography/C.json");
  for (char type : {'C', 'R'}) {
    const auto takes =
        dance_with_melody(type, type == 'C' ? std::vector<int>{2, 4, 6, 7, 8} : std::vector<int>{2, 3, 4, 5});
    ASSERT_EQ(takes.size(), type == 'C' ? 5u : 4u);
    for (const LowDimTake& t : takes) {
      auto refused = find_cycle(t.positions, t.keypose_frames);
      ASSERT_FALSE(refused.ok()) << t.name;
      EXPECT_EQ(refused.error().code, ErrorCode::kNotEnoughData) << t.name;
      EXPECT_NE(refused.error().message.find("mark the dance cycle"), std::string::npos) << t.name;
      CycleOptions never_refuse;
      never_refuse.max_score = 0;
      auto scored = find_cycle(t.positions, t.keypose_frames, never_refuse);
      ASSERT_TRUE(scored.ok()) << t.name;
      std::printf("%s: %zu keyposes, best period %d scores %.2f: refused\n", t.name.c_str(),
                  t.keypose_frames.size(), scored->period, scored->score);
      EXPECT_GT(scored->score, CycleOptions{}.max_score) << t.name;
    }
    auto c = compare(takes, PrototypeApproach::kJoint);
    ASSERT_TRUE(c.ok()) << c.error().message;
    for (size_t i = 0; i < takes.size(); ++i) {
      EXPECT_EQ(c->takes[i].cycle_source, CycleSource::kExcerpt) << takes[i].name;
      EXPECT_EQ(c->takes[i].cycle.start_frame, takes[i].keypose_frames.front()) << takes[i].name;
    }
    LowDimOptions refuse;
    refuse.excerpt_without_cycle = 0;
    auto refused = compare_prototypes(takes, refuse);
    ASSERT_FALSE(refused.ok());
    EXPECT_NE(refused.error().message.find("do not repeat"), std::string::npos) << refused.error().message;
  }
}

// The eigen prototype from three keypose sources, K' = 3, the method's normalisation: the energy keyposes,
// the optimal selection with as many keyposes (over the whole take), and as many uniform poses per cycle.
// A tango instance without an energy keypose is left out of the energy row only, so the two rows can hold
// different cycles; each source is compared with its own uniform baseline.
TEST(ComparePrototypesReal, ThreeKeyposeSourcesOnEverySet) {
  KEYPOSE_REQUIRE_FILE(skeletons, "dance-with-melody/DANCE_C_2/skeletons.json");
  KEYPOSE_REQUIRE_FILE(csv, "choreonet/movement_interval.csv");
  KEYPOSE_REQUIRE_FILE(amc, "cmu-amc/60_12.amc");
  struct Set {
    std::string name;
    std::vector<LowDimTake> energy, optimal;
  };
  const std::vector<Set> sets = {
      {"cha-cha C-26", dance_with_melody('C', {2, 4, 6, 7, 8}, "C-26"),
       dance_with_melody('C', {2, 4, 6, 7, 8}, "C-26", KeyposeMethod::kOptimal)},
      {"rumba R-19", dance_with_melody('R', {2, 3, 4, 5}, "R-19"),
       dance_with_melody('R', {2, 3, 4, 5}, "R-19", KeyposeMethod::kOptimal)},
      {"tango T-3", choreonet_figure("T-3"), choreonet_figure("T-3", KeyposeMethod::kOptimal)},
      {"salsa couple", cmu_salsa(), cmu_salsa(KeyposeMethod::kOptimal)},
  };
  std::printf(
      "K'=3, method normalisation, total end-effector error (m): energy kp / uniform | optimal kp / "
      "uniform (kp per cycle: energy, optimal)\n");
  int optimal_wins = 0, energy_wins = 0, rows = 0;
  for (const Set& set : sets) {
    ASSERT_FALSE(set.energy.empty()) << set.name;
    for (auto approach : {PrototypeApproach::kJoint, PrototypeApproach::kPerAxis}) {
      auto e = compare(set.energy, approach);
      auto k = compare(set.optimal, approach);
      ASSERT_TRUE(e.ok()) << set.name << ": " << e.error().message;
      if (!k.ok()) {
        std::printf("%-14s ap. %s: optimal keyposes: %s\n", set.name.c_str(), approach_name(approach),
                    k.error().message.c_str());
        continue;
      }
      size_t e_kp = 0, k_kp = 0;
      for (const auto& t : e->takes) e_kp += t.keypose_frames.size();
      for (const auto& t : k->takes) k_kp += t.keypose_frames.size();
      std::printf(
          "%-14s ap. %s: %7.1f / %7.1f (%+.1f %%) | %7.1f / %7.1f (%+.1f %%)  (%zu, %zu)  rho3 %.3f / "
          "%.3f\n",
          set.name.c_str(), approach_name(approach), e->keypose_total_mm[2] / 1000,
          e->uniform_total_mm[2] / 1000, 100 * keypose_gain(*e, 3), k->keypose_total_mm[2] / 1000,
          k->uniform_total_mm[2] / 1000, 100 * keypose_gain(*k, 3), e_kp, k_kp, e->rho_keypose[2],
          k->rho_keypose[2]);
      optimal_wins += keypose_gain(*k, 3) > 0;
      energy_wins += keypose_gain(*e, 3) > 0;
      ++rows;
    }
  }
  std::printf("keyposes better than uniform at K'=3: energy %d of %d, optimal %d of %d\n", energy_wins, rows,
              optimal_wins, rows);
  EXPECT_EQ(rows, 8);
  EXPECT_GT(optimal_wins, energy_wins);  // measured: 4 of 8 against 0 of 8
}

TEST(ComparePrototypesReal, ChoreoNetTangoFigure) {
  KEYPOSE_REQUIRE_FILE(csv, "choreonet/movement_interval.csv");
  KEYPOSE_REQUIRE_FILE(c3d, "choreonet/c3d/14.c3d");
  const auto takes = choreonet_figure("T-3");
  ASSERT_EQ(takes.size(), 3u);  // 4 of the 7 instances hold no keypose (printed above)
  const auto c = run_experiment("ChoreoNet tango figure T-3", takes);
  ASSERT_EQ(c.method.size(), 2u);
  ASSERT_EQ(c.posture.size(), 2u);
  expect_figure_findings(c);
}

TEST(ComparePrototypesReal, CmuSalsaCouple) {
  KEYPOSE_REQUIRE_FILE(amc, "cmu-amc/60_12.amc");
  KEYPOSE_REQUIRE_FILE(amc2, "cmu-amc/61_12.amc");
  const auto takes = cmu_salsa();
  ASSERT_EQ(takes.size(), 2u);
  const auto c = run_experiment("CMU salsa couple", takes);
  ASSERT_EQ(c.method.size(), 2u);
  ASSERT_EQ(c.posture.size(), 2u);
  // Pinned as measured: 7 (lead) and 8 (follow) keyposes in the 14 s take, the whole take as the cycle.
  EXPECT_EQ(c.method[0].takes[0].keypose_frames.size(), 7u);
  EXPECT_EQ(c.method[0].takes[1].keypose_frames.size(), 8u);
  for (const PrototypeComparison& m : c.method) EXPECT_GT(m.rho_keypose[2], m.rho_uniform[2]);
  // With the travel in the poses, a tie in approach 1 at K' = 3 (within 5 %) ...
  EXPECT_LT(std::abs(keypose_gain(c.method[0], 3)), 0.05) << keypose_gain(c.method[0], 3);
  // ... and a tie in posture alone too (within 5 %; measured +0.9 % for the keypose prototype at K' = 3,
  // since the mapper sizes the CMU skeletons from their proportions; it was +13 % on the file's own unit).
  EXPECT_LT(std::abs(keypose_gain(c.posture[0], 3)), 0.05) << keypose_gain(c.posture[0], 3);
}

}  // namespace
}  // namespace keypose
