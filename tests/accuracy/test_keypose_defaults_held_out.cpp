// The keypose defaults on data they were not chosen on. The energy formula, weights and smoothing
// (compute_energy.h) and the scale of the thresholds (find_candidates.h) were chosen on the demo's 8
// performers, and the demo's 264 / 264 is measured on the same 8. Here a setting is tuned on performers 1-4
// only, over the same choices and a grid of global thresholds, and then both it and the defaults are scored
// on performers 5-8 and on demos drawn with other seeds (other bodies, timing offsets, paths and noise).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/keypose/extract_keyposes.h"
#include "core/keypose/keypose_accuracy.h"
#include "core/synth/synthesize_dance.h"

namespace keypose {
namespace {

constexpr double kTolerance = 0.1;  // seconds: a sixth of the demo's beat, as in test_keyposes_on_demo

struct DemoSet {
  std::vector<BodyMotion> motions;
  std::vector<std::vector<double>> truth_s;
  BeatGrid beats;
};

DemoSet demo_set(std::uint64_t seed, double noise_m) {
  SynthOptions options;
  options.seed = seed;
  options.marker_noise_m = noise_m;
  options.music = false;
  auto dance = synthesize_dance(options);
  EXPECT_TRUE(dance.ok());
  DemoSet set;
  set.beats = dance->beats;
  for (size_t p = 0; p < dance->performers.size(); ++p) {
    auto motion = prepare_body_motion(dance->performers[p]);
    EXPECT_TRUE(motion.ok());
    set.motions.push_back(std::move(*motion));
    set.truth_s.push_back(dance->truth.performers[p].keypose_times_s);
  }
  return set;
}

// Scores over performers [first, last): keyposes in the danced span only (the ready pose held before the
// first keypose and after the last is not labelled either way), matched one to one within kTolerance.
struct Score {
  int reference = 0, extracted = 0, matched = 0;
  double offset_sum_s = 0;
  double f() const { return reference + extracted ? 2.0 * matched / (reference + extracted) : 0; }
  double offset_ms() const { return matched ? 1000 * offset_sum_s / matched : 0; }
};

Score score(const DemoSet& set, int first, int last, const KeyposeOptions& options) {
  Score s;
  for (int p = first; p < last; ++p) {
    auto k = extract_keyposes(set.motions[p], set.beats, options);
    EXPECT_TRUE(k.ok());
    const std::vector<double>& truth = set.truth_s[p];
    std::vector<double> danced;
    for (const Keypose& kp : k->keyposes)
      if (kp.time_s >= truth.front() - 0.3 && kp.time_s <= truth.back() + 0.3) danced.push_back(kp.time_s);
    const AccuracyScores a = keypose_accuracy(truth, danced, kTolerance);
    s.reference += a.reference_count;
    s.extracted += a.extracted_count;
    s.matched += a.matched;
    for (double t : danced) {
      double nearest = kTolerance + 1;
      for (double r : truth) nearest = std::min(nearest, std::abs(r - t));
      if (nearest <= kTolerance) s.offset_sum_s += nearest;
    }
  }
  return s;
}

struct Candidate {
  std::string name;
  KeyposeOptions options;
};

// The choices the defaults were picked from (test_keyposes_on_demo's FormulaAndWeightChoices) crossed with
// global thresholds around the method's Th_Pr^G 2.5 / Diff_Ht^G 4.8.
std::vector<Candidate> candidates() {
  std::vector<Candidate> out;
  for (auto formula : {EnergyFormula::kSumOfNorms, EnergyFormula::kNormOfSum})
    for (auto weights : {EnergyWeights::kUniform, EnergyWeights::kMass})
      for (double smooth : {0.07, 0.0})
        for (double prime : {1.0, 2.5, 4.0})
          for (double height : {3.0, 4.8, 6.0}) {
            KeyposeOptions o;
            o.energy.formula = formula;
            o.energy.weights = weights;
            o.energy.smooth_sigma_s = smooth;
            o.global.prime_threshold = prime;
            o.global.height_threshold = height;
            char name[96];
            std::snprintf(name, sizeof name, "%s %s smooth %.2f Th_Pr %.1f Diff_Ht %.1f",
                          formula == EnergyFormula::kSumOfNorms ? "sum-of-norms" : "norm-of-sum",
                          weights == EnergyWeights::kUniform ? "uniform" : "mass", smooth, prime, height);
            out.push_back({name, o});
          }
  return out;
}

// The best candidate on performers 1-4 by F, then by the smaller offset from the truth.
Candidate tune_on_first_half(const DemoSet& set) {
  Candidate best;
  Score best_score;
  for (const Candidate& c : candidates()) {
    const Score s = score(set, 0, 4, c.options);
    if (s.f() > best_score.f() + 1e-12 ||
        (std::abs(s.f() - best_score.f()) <= 1e-12 && s.offset_ms() < best_score.offset_ms())) {
      best = c;
      best_score = s;
    }
  }
  std::printf("tuned on performers 1-4: %s (F %.3f, offset %.1f ms)\n", best.name.c_str(), best_score.f(),
              best_score.offset_ms());
  return best;
}

void print(const char* what, const Score& s) {
  std::printf("  %-26s %3d true  %3d extracted  %3d correct  F %.3f  offset %4.1f ms\n", what, s.reference,
              s.extracted, s.matched, s.f(), s.offset_ms());
}

// The defaults, not tuned on performers 5-8, find every keypose there, at the demo's 1 mm noise and at 3 mm,
// and place them within 2 ms as close to the truth as the best setting tuned on performers 1-4 (measured:
// 14.9 / 13.9 ms at 1 mm, 19.1 / 19.1 ms at 3 mm). The demo cannot tell the settings apart by F: the tuned
// one finds every keypose too.
TEST(KeyposeDefaultsHeldOut, DefaultsOnPerformersFiveToEightMatchASettingTunedOnOneToFour) {
  for (double noise_m : {0.001, 0.003}) {
    const DemoSet set = demo_set(1, noise_m);
    ASSERT_EQ(set.motions.size(), 8u);
    std::printf("demo seed 1, noise %.0f mm\n", noise_m * 1000);
    const Candidate tuned = tune_on_first_half(set);
    const Score defaults_held_out = score(set, 4, 8, {});
    const Score tuned_held_out = score(set, 4, 8, tuned.options);
    print("defaults, performers 5-8", defaults_held_out);
    print("tuned, performers 5-8", tuned_held_out);
    EXPECT_EQ(defaults_held_out.matched, defaults_held_out.reference) << noise_m;
    EXPECT_EQ(defaults_held_out.extracted, defaults_held_out.reference) << noise_m;
    EXPECT_LE(defaults_held_out.offset_ms(), tuned_held_out.offset_ms() + 2) << noise_m;
  }
}

// Demos drawn with seeds the defaults never saw: every performer differs in body, timing and path. The
// defaults find every keypose of all three (792) within ±0.1 s, and nothing else, at 1 mm and at 3 mm noise.
TEST(KeyposeDefaultsHeldOut, DefaultsFindEveryKeyposeOfDemosWithOtherSeeds) {
  for (double noise_m : {0.001, 0.003}) {
    Score total;
    for (std::uint64_t seed : {2, 3, 4}) {
      const DemoSet set = demo_set(seed, noise_m);
      const Score s = score(set, 0, 8, {});
      char what[48];
      std::snprintf(what, sizeof what, "seed %d, noise %.0f mm", static_cast<int>(seed), noise_m * 1000);
      print(what, s);
      total.reference += s.reference;
      total.extracted += s.extracted;
      total.matched += s.matched;
      total.offset_sum_s += s.offset_sum_s;
    }
    print("all three seeds", total);
    EXPECT_EQ(total.matched, total.reference) << noise_m;
    EXPECT_EQ(total.extracted, total.reference) << noise_m;
  }
}

}  // namespace
}  // namespace keypose
