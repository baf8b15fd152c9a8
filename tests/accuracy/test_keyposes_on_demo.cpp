// The energy method against the built-in demo's ground truth (all 8 performers), with the earlier
// speed-based method as the baseline, and the measurement behind EnergyOptions' default formula.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/body/prepare_body_motion.h"
#include "core/keypose/extract_keyposes.h"
#include "core/keypose/interpolation_error.h"
#include "core/keypose/keypose_accuracy.h"
#include "core/keypose/speed_keyposes.h"
#include "core/synth/synthesize_dance.h"

namespace keypose {
namespace {

constexpr double kTolerance = 0.1;  // seconds: a sixth of the demo's beat

struct Demo {
  std::vector<BodyMotion> motions;
  BeatGrid beats;
  std::vector<std::vector<double>> truth_s;
  std::vector<std::vector<int>> truth_frames;
};

const Demo& demo() {
  static const Demo d = [] {
    Demo out;
    auto dance = synthesize_dance(SynthOptions{});
    EXPECT_TRUE(dance.ok());
    out.beats = dance->beats;
    for (size_t p = 0; p < dance->performers.size(); ++p) {
      auto motion = prepare_body_motion(dance->performers[p]);
      EXPECT_TRUE(motion.ok());
      out.motions.push_back(std::move(*motion));
      out.truth_s.push_back(dance->truth.performers[p].keypose_times_s);
      out.truth_frames.push_back(dance->truth.performers[p].keypose_frames);
    }
    return out;
  }();
  return d;
}

// Extracted times within the danced span. The ready pose, held on the beats before the first keypose and
// after the last, is a real hold but not labelled either way by the truth, so it is not scored.
std::vector<double> danced_times(const std::vector<Keypose>& k, const std::vector<double>& truth) {
  std::vector<double> t;
  for (const auto& p : k)
    if (p.time_s >= truth.front() - 0.3 && p.time_s <= truth.back() + 0.3) t.push_back(p.time_s);
  return t;
}

AccuracyScores add(AccuracyScores a, const AccuracyScores& b) {
  a.reference_count += b.reference_count;
  a.extracted_count += b.extracted_count;
  a.matched += b.matched;
  a.precision = a.extracted_count ? double(a.matched) / a.extracted_count : 0;
  a.recall = a.reference_count ? double(a.matched) / a.reference_count : 0;
  a.f_measure = a.precision + a.recall > 0 ? 2 * a.precision * a.recall / (a.precision + a.recall) : 0;
  return a;
}

AccuracyScores energy_scores(const KeyposeOptions& options, int performer) {
  const Demo& d = demo();
  auto k = extract_keyposes(d.motions[performer], d.beats, options);
  EXPECT_TRUE(k.ok());
  return keypose_accuracy(d.truth_s[performer], danced_times(k->keyposes, d.truth_s[performer]), kTolerance);
}

AccuracyScores speed_scores(int performer) {
  const Demo& d = demo();
  auto k = speed_keyposes(d.motions[performer], d.beats);
  EXPECT_TRUE(k.ok());
  return keypose_accuracy(d.truth_s[performer], danced_times(k->keyposes, d.truth_s[performer]), kTolerance);
}

TEST(KeyposesOnDemo, EnergyFindsEveryPerformersKeyposes) {
  ASSERT_EQ(demo().motions.size(), 8u);
  AccuracyScores energy_total, speed_total;
  std::printf("performer  true  energy(extracted/correct)  speed(extracted/correct)\n");
  for (int p = 0; p < 8; ++p) {
    const AccuracyScores e = energy_scores({}, p);
    const AccuracyScores s = speed_scores(p);
    std::printf("%9d  %4d  %9d / %-9d  %9d / %d\n", p + 1, e.reference_count, e.extracted_count, e.matched,
                s.extracted_count, s.matched);
    EXPECT_GE(e.recall, 0.9) << "performer " << p + 1;
    EXPECT_GE(e.precision, 0.9) << "performer " << p + 1;
    energy_total = add(energy_total, e);
    speed_total = add(speed_total, s);
  }
  std::printf("energy: precision %.3f recall %.3f   speed: precision %.3f recall %.3f\n",
              energy_total.precision, energy_total.recall, speed_total.precision, speed_total.recall);
  EXPECT_GE(energy_total.recall, 0.97);
  EXPECT_GE(energy_total.precision, 0.97);
  EXPECT_GE(energy_total.f_measure, speed_total.f_measure);
}

// The measurement behind the default formula, weights and smoothing (compute_energy.h): the demo with its
// default 1 mm marker noise, and again with 3 mm, where the choices separate.
struct ChoiceScore {
  AccuracyScores total;
  double mean_offset_ms = 0;  // mean |extracted − true| over the matched keyposes
};

ChoiceScore score_choice(const std::vector<BodyMotion>& motions, const SynthDance& dance,
                         const KeyposeOptions& o) {
  ChoiceScore out;
  double offsets = 0;
  int matched = 0;
  for (size_t p = 0; p < motions.size(); ++p) {
    const auto& truth = dance.truth.performers[p].keypose_times_s;
    auto k = extract_keyposes(motions[p], dance.beats, o);
    EXPECT_TRUE(k.ok());
    const std::vector<double> times = danced_times(k->keyposes, truth);
    out.total = add(out.total, keypose_accuracy(truth, times, kTolerance));
    for (double t : times) {
      double nearest = 1e9;
      for (double r : truth) nearest = std::min(nearest, std::abs(r - t));
      if (nearest <= kTolerance) {
        offsets += nearest;
        ++matched;
      }
    }
  }
  out.mean_offset_ms = matched ? 1000 * offsets / matched : 0;
  return out;
}

TEST(KeyposesOnDemo, FormulaAndWeightChoices) {
  for (double noise_m : {0.001, 0.003}) {
    SynthOptions so;
    so.marker_noise_m = noise_m;
    auto dance = synthesize_dance(so);
    ASSERT_TRUE(dance.ok());
    std::vector<BodyMotion> motions;
    for (const Take& t : dance->performers) motions.push_back(*prepare_body_motion(t));
    std::printf("noise %.0f mm: formula       weights  smooth_s  precision  recall  offset_ms\n",
                noise_m * 1000);
    std::map<std::string, ChoiceScore> scores;
    for (auto formula : {EnergyFormula::kSumOfNorms, EnergyFormula::kNormOfSum}) {
      for (auto weights : {EnergyWeights::kUniform, EnergyWeights::kMass}) {
        for (double smooth : {0.07, 0.0}) {
          if (smooth == 0 && (formula != EnergyFormula::kSumOfNorms || weights != EnergyWeights::kUniform))
            continue;
          KeyposeOptions o;
          o.energy.weights = weights;
          o.energy.formula = formula;
          o.energy.smooth_sigma_s = smooth;
          const std::string name =
              std::string(formula == EnergyFormula::kSumOfNorms ? "sum-of-norms" : "norm-of-sum") +
              (weights == EnergyWeights::kUniform ? " uniform" : " mass") + (smooth > 0 ? "" : " raw");
          const ChoiceScore c = score_choice(motions, *dance, o);
          scores[name] = c;
          std::printf("              %-13s %-7s  %8.2f  %9.3f  %6.3f  %9.1f\n",
                      formula == EnergyFormula::kSumOfNorms ? "sum-of-norms" : "norm-of-sum",
                      weights == EnergyWeights::kUniform ? "uniform" : "mass", smooth, c.total.precision,
                      c.total.recall, c.mean_offset_ms);
        }
      }
    }
    const ChoiceScore& best = scores["sum-of-norms uniform"];
    // The default places keyposes closest to the truth, and (with more noise) finds the most.
    EXPECT_LT(best.mean_offset_ms, scores["norm-of-sum uniform"].mean_offset_ms) << noise_m;
    // With more noise the mass weights (which lean on the few trunk markers) place them worse; at 1 mm it is
    // a tie.
    if (noise_m > 0.002) EXPECT_LT(best.mean_offset_ms, scores["sum-of-norms mass"].mean_offset_ms);
    EXPECT_LT(best.mean_offset_ms, scores["sum-of-norms uniform raw"].mean_offset_ms) << noise_m;
    for (const auto& [name, c] : scores) EXPECT_GE(best.total.f_measure, c.total.f_measure) << name;
  }
}

TEST(KeyposesOnDemo, ThresholdSweepStaysAccurate) {
  const Demo& d = demo();
  auto energy = compute_energy(d.motions[0]);
  ASSERT_TRUE(energy.ok());
  std::vector<double> danced_beats;  // the beats of the danced span (see danced_times)
  for (double b : d.beats.times_s)
    if (b >= d.truth_s[0].front() - 0.3 && b <= d.truth_s[0].back() + 0.3) danced_beats.push_back(b);
  auto rows = sweep_thresholds(*energy, danced_beats, d.truth_s[0]);
  ASSERT_TRUE(rows.ok());
  std::printf("Th_Pr^G  Diff_Ht^G  global P/R      combined P/R\n");
  for (const auto& r : *rows)
    std::printf("%7.1f  %9.1f  %.3f / %.3f   %.3f / %.3f\n", r.prime_threshold, r.height_threshold,
                r.global_only.precision, r.global_only.recall, r.combined.precision, r.combined.recall);
  // The method's observation: over a wide range of thresholds the combined result stays accurate.
  for (const auto& r : *rows)
    if (r.prime_threshold >= 1.5 && r.prime_threshold <= 5 && r.height_threshold <= 6)
      EXPECT_GE(r.combined.f_measure, 0.9) << r.prime_threshold << " " << r.height_threshold;
}

TEST(KeyposesOnDemo, KeyposesCompressBetterThanUniformPoses) {
  const Demo& d = demo();
  for (int p = 0; p < 8; ++p) {
    auto k = extract_keyposes(d.motions[p], d.beats);
    ASSERT_TRUE(k.ok());
    std::vector<int> frames;
    for (const auto& kp : k->keyposes) frames.push_back(kp.frame);
    auto err = interpolation_error(d.motions[p].positions, frames);
    ASSERT_TRUE(err.ok());
    std::printf("performer %d: %d keyposes, rebuild error %.1f mm (keyposes) vs %.1f mm (uniform)\n", p + 1,
                err->pose_count, err->keypose_mm, err->uniform_mm);
    EXPECT_LT(err->keypose_mm, err->uniform_mm);
  }
}

}  // namespace
}  // namespace keypose
