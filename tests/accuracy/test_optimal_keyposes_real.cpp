// Real data beyond ChoreoNet (that is test_keyposes_on_choreonet): the motion rebuilt by interpolating
// between keyposes, for the energy method, the beat-aligned optimal selection with as many keyposes, and as
// many uniformly spaced poses, on every dance-with-melody sequence, the HDM05/CMU C3D takes, the CMU AMC
// takes and the BVH files. Beats: dance-with-melody from ChoreoNet's choreography (its beat counts over the
// music span), every other take from its own motion (beats_from_motion: none of them has music). Prints every
// take; asserts the relations that hold on these data.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/body/prepare_body_motion.h"
#include "core/io/read_take.h"
#include "core/keypose/extract_keyposes.h"
#include "core/keypose/interpolation_error.h"
#include "core/rhythm/beats_from_motion.h"
#include "support/test_data.h"

namespace keypose {
namespace {

struct Measured {
  std::string set, name;
  int frames = 0, keyposes = 0;
  double seconds = 0, energy_mm = 0, optimal_mm = 0, uniform_mm = 0, optimal_ms = 0;
};

std::vector<int> frames_of(const std::vector<Keypose>& k) {
  std::vector<int> f;
  for (const Keypose& p : k) f.push_back(p.frame);
  return f;
}

// Energy and optimal keyposes of one take; nullopt (printed) when the take has no keypose to compare.
std::optional<Measured> measure(const std::string& set, const std::string& name, const BodyMotion& motion,
                                const BeatGrid& beats) {
  auto energy = extract_keyposes(motion, beats);
  EXPECT_TRUE(energy.ok()) << name << ": " << energy.error().message;
  if (!energy.ok()) return std::nullopt;
  if (energy->keyposes.empty()) {
    std::printf("%-10s %-40s no energy keypose: left out\n", set.c_str(), name.c_str());
    return std::nullopt;
  }
  KeyposeOptions o;
  o.method = KeyposeMethod::kOptimal;
  const auto start = std::chrono::steady_clock::now();
  auto optimal = extract_keyposes(motion, beats, o);
  const double ms = 1000 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(optimal.ok()) << name << ": " << optimal.error().message;
  if (!optimal.ok()) return std::nullopt;
  auto e = interpolation_error(motion.positions, frames_of(energy->keyposes));
  auto k = interpolation_error(motion.positions, frames_of(optimal->keyposes));
  EXPECT_TRUE(e.ok() && k.ok()) << name;
  if (!e.ok() || !k.ok()) return std::nullopt;
  EXPECT_EQ(k->pose_count, e->pose_count) << name;  // as many poses, so one uniform rebuild serves both
  Measured m{set,
             name,
             static_cast<int>(motion.positions.rows()),
             e->pose_count,
             motion.positions.rows() / motion.fps,
             e->keypose_mm,
             k->keypose_mm,
             e->uniform_mm,
             ms};
  std::printf(
      "%-10s %-40s %6d frames %3d keyposes: energy %6.1f  optimal %6.1f  uniform %6.1f mm  (%.0f ms)\n",
      set.c_str(), name.c_str(), m.frames, m.keyposes, m.energy_mm, m.optimal_mm, m.uniform_mm, ms);
  return m;
}

Result<BodyMotion> read_motion(const std::string& path, const std::string& companion = "") {
  auto take = read_take(testing::read_bytes(path), path,
                        companion.empty() ? std::vector<std::uint8_t>{} : testing::read_bytes(companion));
  if (!take) return take.error();
  return prepare_body_motion(*take);
}

std::optional<BeatGrid> motion_beats(const BodyMotion& motion, const std::string& name) {
  auto energy = compute_energy(motion);
  if (!energy) return std::nullopt;
  auto beats = beats_from_motion(*energy);
  if (!beats) {
    std::printf("%-51s no beats from its motion (%s): left out\n", name.c_str(),
                beats.error().message.c_str());
    return std::nullopt;
  }
  return *beats;
}

// dance-with-melody: the choreography's figures' beat counts spread evenly over start_pos..end_pos (25 fps).
std::optional<BeatGrid> choreography_beats(const std::string& sequence) {
  const char type = sequence[std::string("DANCE_").size()];
  const std::string path = testing::data_path(std::string("choreonet/choreography/") + type + ".json");
  if (path.empty()) return std::nullopt;
  const auto text = testing::read_bytes(path);
  for (const auto& d : nlohmann::json::parse(text.begin(), text.end())) {
    if (d.at("name") != sequence) continue;
    int beats = 0;
    for (const auto& count : d.at("durations")) beats += count.get<int>();
    const double span_s = (d.at("end_pos").get<double>() - d.at("start_pos").get<double>()) / 25;
    BeatGrid g;
    for (int k = 0; k <= beats; ++k) g.times_s.push_back(k * span_s / beats);
    g.confidence.assign(g.times_s.size(), 1.0);
    g.source = BeatSource::kFile;
    return g;
  }
  return std::nullopt;
}

std::vector<std::string> files_in(const std::string& folder, const std::string& extension) {
  std::vector<std::string> out;
  const std::string dir = testing::data_path(folder);
  if (dir.empty()) return out;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == extension) out.push_back(entry.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Measured> every_take() {
  std::vector<Measured> out;
  auto keep = [&](std::optional<Measured> m) {
    if (m) out.push_back(*m);
  };
  for (const std::string& dir : [] {
         std::vector<std::string> d;
         const std::string root = testing::data_path("dance-with-melody");
         if (!root.empty())
           for (const auto& e : std::filesystem::directory_iterator(root))
             if (e.is_directory()) d.push_back(e.path().filename().string());
         std::sort(d.begin(), d.end());
         return d;
       }()) {
    auto motion = read_motion(testing::data_path("dance-with-melody/" + dir + "/skeletons.json"));
    EXPECT_TRUE(motion.ok()) << dir;
    if (!motion.ok()) continue;
    std::optional<BeatGrid> beats = choreography_beats(dir);
    const std::string set = beats ? "melody" : "melody*";  // * beats from the motion
    if (!beats) beats = motion_beats(*motion, dir);
    if (beats) keep(measure(set, dir, *motion, *beats));
  }
  for (const std::string& path : files_in("hdm05-cmu", ".c3d")) {
    const std::string name = std::filesystem::path(path).filename().string();
    auto motion = read_motion(path);
    EXPECT_TRUE(motion.ok()) << name;
    if (!motion.ok()) continue;
    if (auto beats = motion_beats(*motion, name)) keep(measure("hdm05-cmu", name, *motion, *beats));
  }
  for (const std::string& amc : files_in("cmu-amc", ".amc")) {
    const std::string name = std::filesystem::path(amc).filename().string();
    const std::string asf = testing::data_path("cmu-amc/" + name.substr(0, name.find('_')) + ".asf");
    auto motion = read_motion(amc, asf);
    EXPECT_TRUE(motion.ok()) << name;
    if (!motion.ok()) continue;
    if (auto beats = motion_beats(*motion, name)) keep(measure("cmu-amc", name, *motion, *beats));
  }
  for (const char* folder : {"bvh/bandai-namco", "bvh/xia-style", "bvh/parser-tests"})
    for (const std::string& path : files_in(folder, ".bvh")) {
      const std::string name = std::filesystem::path(path).filename().string();
      auto motion = read_motion(path);
      if (!motion.ok()) {
        std::printf("%-51s not readable as a body (%s): left out\n", name.c_str(),
                    motion.error().message.c_str());
        continue;
      }
      if (auto beats = motion_beats(*motion, name)) keep(measure("bvh", name, *motion, *beats));
    }
  return out;
}

TEST(OptimalKeyposesReal, RebuildAgainstEnergyKeyposesAndUniformPosesOnEverySet) {
  KEYPOSE_REQUIRE_FILE(melody, "dance-with-melody/DANCE_C_2/skeletons.json");
  const std::vector<Measured> takes = every_take();
  ASSERT_GT(takes.size(), 20u);
  std::map<std::string, std::vector<const Measured*>> by_set;
  for (const Measured& m : takes) by_set[m.set.substr(0, m.set.find('*'))].push_back(&m);
  by_set["all"] = {};
  for (const Measured& m : takes) by_set["all"].push_back(&m);
  std::printf(
      "set        takes  mean energy / optimal / uniform mm   optimal better than uniform / energy\n");
  for (const auto& [set, list] : by_set) {
    double e = 0, k = 0, u = 0;
    int beats_uniform = 0, beats_energy = 0;
    for (const Measured* m : list) {
      e += m->energy_mm;
      k += m->optimal_mm;
      u += m->uniform_mm;
      beats_uniform += m->optimal_mm < m->uniform_mm;
      beats_energy += m->optimal_mm < m->energy_mm;
    }
    const double n = static_cast<double>(list.size());
    std::printf("%-10s %5zu  %6.1f / %6.1f / %6.1f              %d of %zu (%.0f %%) / %d of %zu\n",
                set.c_str(), list.size(), e / n, k / n, u / n, beats_uniform, list.size(),
                100 * beats_uniform / n, beats_energy, list.size());
  }
  int beats_uniform = 0, beats_energy = 0;
  double slowest_ms_per_minute = 0;
  for (const Measured& m : takes) {
    beats_uniform += m.optimal_mm < m.uniform_mm;
    beats_energy += m.optimal_mm <= m.energy_mm;
    slowest_ms_per_minute = std::max(slowest_ms_per_minute, m.optimal_ms / (m.seconds / 60));
  }
  std::printf("optimal: slowest %.0f ms per minute of motion (energy curves included)\n",
              slowest_ms_per_minute);
  // Measured: better than both on all 32 takes; asserted with room for one take on either side.
  EXPECT_GE(beats_energy, static_cast<int>(takes.size()) - 1);
  EXPECT_GE(beats_uniform, static_cast<int>(0.9 * takes.size()));
}

}  // namespace
}  // namespace keypose
