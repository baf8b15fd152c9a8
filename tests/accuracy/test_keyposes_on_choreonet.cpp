// Real data: ChoreoNet's ballroom figures (raw Vicon C3D, 80 Hz). A figure boundary is where one figure's
// closing pose is held and the next begins, the nearest real ground truth for keyposes; the beat grid is each
// figure's span divided by its number of beats. The energy method must do at least as well as the earlier
// speed-based method.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/io/read_c3d.h"
#include "core/keypose/extract_keyposes.h"
#include "core/keypose/interpolation_error.h"
#include "core/keypose/keypose_accuracy.h"
#include "core/keypose/speed_keyposes.h"
#include "support/test_data.h"

namespace keypose {
namespace {

constexpr double kFps = 80;          // the CSV's frame indices
constexpr double kTolerance = 0.15;  // seconds: about a third of a beat at these tempi

struct Figure {
  double start_frame = 0, end_frame = 0;
  int beats = 0;
};

std::map<std::string, std::vector<Figure>> read_figures(const std::string& path) {
  const auto bytes = testing::read_bytes(path);
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  std::map<std::string, std::vector<Figure>> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    // Skip rows that are no figure (tag NIL) or give no beat count (T-0-0 in 17); lines end in CR LF.
    if (f.size() < 7 || f[1] == "NIL" || f[6].find_first_of("0123456789") == std::string::npos) continue;
    out[f[0]].push_back({std::stod(f[4]), std::stod(f[5]), std::stoi(f[6])});
  }
  return out;
}

struct TakeTruth {
  BeatGrid beats;
  std::vector<double> boundaries_s;
};

TakeTruth truth_of(std::vector<Figure> figures, double duration_s) {
  std::sort(figures.begin(), figures.end(), [](auto& a, auto& b) { return a.start_frame < b.start_frame; });
  TakeTruth t;
  auto add_unique = [](std::vector<double>& v, double x) {
    if (v.empty() || std::abs(v.back() - x) > 0.1) v.push_back(x);
  };
  for (const Figure& f : figures) {
    const double period = (f.end_frame - f.start_frame) / f.beats;
    for (int k = 0; k <= f.beats; ++k) add_unique(t.beats.times_s, (f.start_frame + k * period) / kFps);
    for (double b : {f.start_frame / kFps, f.end_frame / kFps})
      if (b > 0.3 && b < duration_s - 0.3) add_unique(t.boundaries_s, b);  // no stop can be seen at the ends
  }
  t.beats.source = BeatSource::kFile;
  t.beats.confidence.assign(t.beats.times_s.size(), 1.0);
  return t;
}

std::vector<double> times_of(const std::vector<Keypose>& k) {
  std::vector<double> t;
  for (const auto& p : k) t.push_back(p.time_s);
  return t;
}

TEST(KeyposesOnChoreoNet, EnergyFindsFigureBoundariesAtLeastAsWellAsSpeedBaseline) {
  KEYPOSE_REQUIRE_FILE(csv, "choreonet/movement_interval.csv");
  const auto figures = read_figures(csv);
  AccuracyScores energy_total, speed_total, every_beat;
  std::vector<SweepRow> sweep_total;  // figures 2.27–2.30 over all takes
  int takes = 0;
  std::printf("take          beats  true  energy(extracted/correct)  speed(extracted/correct)\n");
  for (const auto& [file, figs] : figures) {
    const std::string path = testing::data_path("choreonet/c3d/" + file + ".c3d");
    if (path.empty()) continue;  // 20.c3d is missing from the source snapshot
    const auto bytes = testing::read_bytes(path);
    auto take = read_c3d(bytes);
    ASSERT_TRUE(take.ok()) << file << ": " << take.error().message;
    ASSERT_NEAR(take->fps, kFps, 1e-6) << file;
    auto motion = prepare_body_motion(*take);
    ASSERT_TRUE(motion.ok()) << file << ": " << motion.error().message;
    const TakeTruth truth = truth_of(figs, take->duration_s());
    auto energy = extract_keyposes(*motion, truth.beats);
    ASSERT_TRUE(energy.ok()) << energy.error().message;
    auto speed = speed_keyposes(*motion, truth.beats);
    ASSERT_TRUE(speed.ok()) << speed.error().message;
    const AccuracyScores e = keypose_accuracy(truth.boundaries_s, times_of(energy->keyposes), kTolerance);
    const AccuracyScores s = keypose_accuracy(truth.boundaries_s, times_of(speed->keyposes), kTolerance);
    std::printf("%-12s  %5zu  %4d  %9d / %-9d  %9d / %d\n", file.c_str(), truth.beats.times_s.size(),
                e.reference_count, e.extracted_count, e.matched, s.extracted_count, s.matched);
    auto rows = sweep_thresholds(energy->energy, truth.beats.times_s, truth.boundaries_s, {}, [] {
      SweepOptions o;
      o.tolerance_s = kTolerance;
      return o;
    }());
    ASSERT_TRUE(rows.ok());
    if (sweep_total.empty()) sweep_total.resize(rows->size());
    for (size_t r = 0; r < rows->size(); ++r) {
      sweep_total[r].prime_threshold = (*rows)[r].prime_threshold;
      sweep_total[r].height_threshold = (*rows)[r].height_threshold;
      sweep_total[r].global_only = pool_accuracy(sweep_total[r].global_only, (*rows)[r].global_only);
      sweep_total[r].combined = pool_accuracy(sweep_total[r].combined, (*rows)[r].combined);
    }
    every_beat =
        pool_accuracy(every_beat, keypose_accuracy(truth.boundaries_s, truth.beats.times_s, kTolerance));
    energy_total = pool_accuracy(energy_total, e);
    speed_total = pool_accuracy(speed_total, s);
    ++takes;
  }
  std::printf("energy: precision %.3f recall %.3f f %.3f   speed: precision %.3f recall %.3f f %.3f\n",
              energy_total.precision, energy_total.recall, energy_total.f_measure, speed_total.precision,
              speed_total.recall, speed_total.f_measure);
  std::printf("Th_Pr^G  Diff_Ht^G  global P/R      combined P/R\n");
  for (const auto& r : sweep_total)
    std::printf("%7.1f  %9.1f  %.3f / %.3f   %.3f / %.3f\n", r.prime_threshold, r.height_threshold,
                r.global_only.precision, r.global_only.recall, r.combined.precision, r.combined.recall);
  // A higher prime threshold admits more minima: recall grows from the strictest to the loosest setting.
  ASSERT_FALSE(sweep_total.empty());
  EXPECT_GT(sweep_total[10].global_only.recall, sweep_total[0].global_only.recall);
  std::printf("a keypose on every beat: precision %.3f (chance level)\n", every_beat.precision);
  EXPECT_GE(takes, 10);
  EXPECT_EQ(energy_total.reference_count, 120);
  EXPECT_GE(energy_total.recall, speed_total.recall);
  EXPECT_GE(energy_total.precision, speed_total.precision);
  EXPECT_GE(energy_total.f_measure, speed_total.f_measure);
  // Ballroom figures flow into each other: a boundary is only a mild dip of the energy (about 15 % below the
  // mean), so neither method gets far above the chance precision. The energy method finds a third of them.
  EXPECT_GE(energy_total.recall, 0.25);
}

// The compression check on real takes: the motion rebuilt by interpolating between its keyposes, against as
// many uniformly spaced poses (mean distance per marker and frame).
TEST(KeyposesOnChoreoNet, RebuildErrorOfKeyposesAgainstAsManyUniformPosesPin) {
  KEYPOSE_REQUIRE_FILE(csv, "choreonet/movement_interval.csv");
  const auto figures = read_figures(csv);
  double keypose_sum = 0, uniform_sum = 0;
  int takes = 0, keypose_wins = 0;
  for (const auto& [file, figs] : figures) {
    const std::string path = testing::data_path("choreonet/c3d/" + file + ".c3d");
    if (path.empty()) continue;
    auto take = read_c3d(testing::read_bytes(path));
    ASSERT_TRUE(take.ok()) << file;
    auto motion = prepare_body_motion(*take);
    ASSERT_TRUE(motion.ok()) << file;
    auto energy = extract_keyposes(*motion, truth_of(figs, take->duration_s()).beats);
    ASSERT_TRUE(energy.ok()) << file;
    std::vector<int> frames;
    for (const auto& k : energy->keyposes) frames.push_back(k.frame);
    auto err = interpolation_error(motion->positions, frames);
    ASSERT_TRUE(err.ok()) << file << ": " << err.error().message;
    std::printf("%-12s %3d keyposes: %6.1f mm (keyposes) vs %6.1f mm (uniform)\n", file.c_str(),
                err->pose_count, err->keypose_mm, err->uniform_mm);
    keypose_sum += err->keypose_mm;
    uniform_sum += err->uniform_mm;
    keypose_wins += err->keypose_mm < err->uniform_mm;
    ++takes;
  }
  ASSERT_GT(takes, 10);
  std::printf("mean over %d takes: %.1f mm (keyposes) vs %.1f mm (uniform); keyposes better on %d\n", takes,
              keypose_sum / takes, uniform_sum / takes, keypose_wins);
  EXPECT_LT(keypose_sum, 1.6 * uniform_sum);
  EXPECT_GE(keypose_wins, 4);
}

// The beat-aligned optimal selection with as many keyposes as the energy method finds, on the same takes and
// beats: its rebuild error against the energy keyposes' and as many uniform poses', and its figure-boundary
// precision / recall beside the energy method's. Several takes have long stretches outside every labelled
// figure (14: the first 13 s), where there is no beat and so no keypose, while uniform poses go there too;
// the second table is each take trimmed to its first..last beat (as a user would trim it).
TEST(KeyposesOnChoreoNet, OptimalKeyposesAgainstEnergyAndUniform) {
  KEYPOSE_REQUIRE_FILE(csv, "choreonet/movement_interval.csv");
  const auto figures = read_figures(csv);
  double energy_sum = 0, optimal_sum = 0, uniform_sum = 0;
  int takes = 0, beats_uniform = 0, beats_energy = 0;
  AccuracyScores energy_total, optimal_total;
  std::printf("take          K   energy / optimal / uniform mm   boundaries energy / optimal correct\n");
  for (const auto& [file, figs] : figures) {
    const std::string path = testing::data_path("choreonet/c3d/" + file + ".c3d");
    if (path.empty()) continue;
    auto take = read_c3d(testing::read_bytes(path));
    ASSERT_TRUE(take.ok()) << file;
    auto motion = prepare_body_motion(*take);
    ASSERT_TRUE(motion.ok()) << file;
    const TakeTruth truth = truth_of(figs, take->duration_s());
    auto energy = extract_keyposes(*motion, truth.beats);
    ASSERT_TRUE(energy.ok()) << file;
    KeyposeOptions o;
    o.method = KeyposeMethod::kOptimal;
    auto optimal = extract_keyposes(*motion, truth.beats, o);
    ASSERT_TRUE(optimal.ok()) << file << ": " << optimal.error().message;
    std::vector<int> ef, kf;
    for (const auto& k : energy->keyposes) ef.push_back(k.frame);
    for (const auto& k : optimal->keyposes) kf.push_back(k.frame);
    auto e = interpolation_error(motion->positions, ef);
    auto k = interpolation_error(motion->positions, kf);
    ASSERT_TRUE(e.ok() && k.ok()) << file;
    const AccuracyScores eb = keypose_accuracy(truth.boundaries_s, times_of(energy->keyposes), kTolerance);
    const AccuracyScores kb = keypose_accuracy(truth.boundaries_s, times_of(optimal->keyposes), kTolerance);
    std::printf("%-12s %3d  %6.1f / %6.1f / %6.1f          %3d / %3d of %d\n", file.c_str(), e->pose_count,
                e->keypose_mm, k->keypose_mm, e->uniform_mm, eb.matched, kb.matched, eb.reference_count);
    energy_sum += e->keypose_mm;
    optimal_sum += k->keypose_mm;
    uniform_sum += e->uniform_mm;
    beats_uniform += k->keypose_mm < e->uniform_mm;
    beats_energy += k->keypose_mm < e->keypose_mm;
    energy_total = pool_accuracy(energy_total, eb);
    optimal_total = pool_accuracy(optimal_total, kb);
    ++takes;
  }
  ASSERT_GT(takes, 10);
  std::printf(
      "mean over %d takes: %.1f (energy) / %.1f (optimal) / %.1f mm (uniform); optimal better than "
      "uniform on %d, than energy on %d\n",
      takes, energy_sum / takes, optimal_sum / takes, uniform_sum / takes, beats_uniform, beats_energy);
  std::printf("figure boundaries: energy P %.2f R %.2f, optimal P %.2f R %.2f (%d / %d extracted)\n",
              energy_total.precision, energy_total.recall, optimal_total.precision, optimal_total.recall,
              energy_total.extracted_count, optimal_total.extracted_count);
  EXPECT_LT(optimal_sum, energy_sum);
  EXPECT_LT(optimal_sum, uniform_sum);
  EXPECT_EQ(beats_energy, takes);  // measured: 13 of 13
  EXPECT_GE(beats_uniform, 10);    // measured: 10 of 13 (the misses: beatless stretches, above)
  EXPECT_LT(optimal_total.precision, energy_total.precision);  // measured: 0.07 vs 0.19

  // The same takes trimmed to their beats.
  double trimmed_energy = 0, trimmed_optimal = 0, trimmed_uniform = 0;
  int trimmed_beats_uniform = 0, trimmed_takes = 0;
  for (const auto& [file, figs] : figures) {
    const std::string path = testing::data_path("choreonet/c3d/" + file + ".c3d");
    if (path.empty()) continue;
    auto take = read_c3d(testing::read_bytes(path));
    ASSERT_TRUE(take.ok()) << file;
    auto motion = prepare_body_motion(*take);
    ASSERT_TRUE(motion.ok()) << file;
    const TakeTruth truth = truth_of(figs, take->duration_s());
    const int first = std::max(0, static_cast<int>(std::floor(truth.beats.times_s.front() * kFps)));
    const int last = std::min(static_cast<int>(motion->positions.rows()) - 1,
                              static_cast<int>(std::ceil(truth.beats.times_s.back() * kFps)));
    BodyMotion trimmed = *motion;
    trimmed.positions = motion->positions.middleRows(first, last - first + 1);
    BeatGrid beats = truth.beats;
    for (double& t : beats.times_s) t -= first / kFps;
    auto energy = extract_keyposes(trimmed, beats);
    KeyposeOptions o;
    o.method = KeyposeMethod::kOptimal;
    auto optimal = extract_keyposes(trimmed, beats, o);
    ASSERT_TRUE(energy.ok() && optimal.ok()) << file;
    if (energy->keyposes.empty()) continue;
    std::vector<int> ef, kf;
    for (const auto& k : energy->keyposes) ef.push_back(k.frame);
    for (const auto& k : optimal->keyposes) kf.push_back(k.frame);
    auto e = interpolation_error(trimmed.positions, ef);
    auto k = interpolation_error(trimmed.positions, kf);
    ASSERT_TRUE(e.ok() && k.ok()) << file;
    std::printf("trimmed %-12s frames %5d..%5d %3d keyposes: %6.1f / %6.1f / %6.1f mm\n", file.c_str(), first,
                last, e->pose_count, e->keypose_mm, k->keypose_mm, e->uniform_mm);
    trimmed_energy += e->keypose_mm;
    trimmed_optimal += k->keypose_mm;
    trimmed_uniform += e->uniform_mm;
    trimmed_beats_uniform += k->keypose_mm < e->uniform_mm;
    ++trimmed_takes;
  }
  std::printf(
      "trimmed to the beats, mean over %d takes: %.1f (energy) / %.1f (optimal) / %.1f mm (uniform); "
      "optimal better than uniform on %d\n",
      trimmed_takes, trimmed_energy / trimmed_takes, trimmed_optimal / trimmed_takes,
      trimmed_uniform / trimmed_takes, trimmed_beats_uniform);
  EXPECT_LT(trimmed_optimal, trimmed_uniform);
}

}  // namespace
}  // namespace keypose
