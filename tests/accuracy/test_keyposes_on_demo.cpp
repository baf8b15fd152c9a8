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

// Extracted times within the danced span (for the speed baseline, which marks the still ready pose before the
// first keypose and after the last; the truth does not label it).
std::vector<double> danced_times(const std::vector<Keypose>& k, const std::vector<double>& truth) {
  std::vector<double> t;
  for (const auto& p : k)
    if (p.time_s >= truth.front() - 0.3 && p.time_s <= truth.back() + 0.3) t.push_back(p.time_s);
  return t;
}

std::vector<double> times_of(const std::vector<Keypose>& k) {
  std::vector<double> t;
  for (const auto& p : k) t.push_back(p.time_s);
  return t;
}

std::vector<int> frames_of(const std::vector<Keypose>& k) {
  std::vector<int> f;
  for (const auto& p : k) f.push_back(p.frame);
  return f;
}

AccuracyScores speed_scores(int performer) {
  const Demo& d = demo();
  auto k = speed_keyposes(d.motions[performer], d.beats);
  EXPECT_TRUE(k.ok());
  return keypose_accuracy(d.truth_s[performer], danced_times(k->keyposes, d.truth_s[performer]), kTolerance);
}

// Every keypose extracted is scored: the still ready pose before and after the dance is no keypose
// (merge_still_keyposes), so the defaults give exactly the demo's 33 per performer. The speed baseline has no
// such rule and is scored within the danced span.
TEST(KeyposesOnDemo, EnergyFindsExactlyEveryPerformersKeyposes) {
  ASSERT_EQ(demo().motions.size(), 8u);
  AccuracyScores energy_total, speed_total;
  std::printf("performer  true  energy(extracted/correct)  speed(extracted/correct)\n");
  for (int p = 0; p < 8; ++p) {
    const Demo& d = demo();
    auto k = extract_keyposes(d.motions[p], d.beats);
    ASSERT_TRUE(k.ok());
    const AccuracyScores e = keypose_accuracy(d.truth_s[p], times_of(k->keyposes), kTolerance);
    const AccuracyScores s = speed_scores(p);
    std::printf("%9d  %4d  %9d / %-9d  %9d / %d\n", p + 1, e.reference_count, e.extracted_count, e.matched,
                s.extracted_count, s.matched);
    EXPECT_EQ(e.reference_count, 33) << "performer " << p + 1;
    EXPECT_EQ(e.extracted_count, e.reference_count) << "performer " << p + 1;
    EXPECT_EQ(e.matched, e.reference_count) << "performer " << p + 1;
    energy_total = pool_accuracy(energy_total, e);
    speed_total = pool_accuracy(speed_total, s);
  }
  std::printf("energy: precision %.3f recall %.3f   speed: precision %.3f recall %.3f\n",
              energy_total.precision, energy_total.recall, speed_total.precision, speed_total.recall);
  EXPECT_GE(energy_total.f_measure, speed_total.f_measure);
}

// The measurement behind KeyposeOptions::still_m: with the merge off, the RMS marker motion between
// consecutive keyposes in the ready pose (before the first or after the last true keypose) against that
// between consecutive danced ones, at the demo's 1 mm marker noise and at 3 mm.
TEST(KeyposesOnDemo, StillPosesAreOneKeypose) {
  for (double noise_m : {0.001, 0.003}) {
    SynthOptions so;
    so.marker_noise_m = noise_m;
    auto dance = synthesize_dance(so);
    ASSERT_TRUE(dance.ok());
    double ready_max = 0, danced_min = 1e9;
    int unmerged_min = 1 << 30, unmerged_max = 0;
    for (size_t p = 0; p < dance->performers.size(); ++p) {
      auto motion = prepare_body_motion(dance->performers[p]);
      ASSERT_TRUE(motion.ok());
      KeyposeOptions all;
      all.still_m = 0;
      auto k = extract_keyposes(*motion, dance->beats, all);
      ASSERT_TRUE(k.ok());
      const int count = static_cast<int>(k->keyposes.size());
      unmerged_min = std::min(unmerged_min, count);
      unmerged_max = std::max(unmerged_max, count);
      const auto& truth = dance->truth.performers[p].keypose_times_s;
      const MatrixRX x = motion->positions.cast<double>();
      auto motion_between = [&](int a, int b) {
        double largest = 0;
        for (int t = a; t <= b; ++t) largest = std::max(largest, (x.row(t) - x.row(a)).squaredNorm() / 33);
        return std::sqrt(largest);
      };
      auto danced = [&](double t) { return t >= truth.front() - 0.3 && t <= truth.back() + 0.3; };
      std::vector<int> ends{0};  // the take's first frame, the keyposes, its last frame
      for (const Keypose& kp : k->keyposes) ends.push_back(kp.frame);
      ends.push_back(static_cast<int>(x.rows()) - 1);
      for (size_t i = 0; i + 1 < ends.size(); ++i) {
        const double ta = ends[i] / motion->fps, tb = ends[i + 1] / motion->fps;
        const double m = motion_between(ends[i], ends[i + 1]);
        if (danced(ta) && danced(tb)) danced_min = std::min(danced_min, m);
        if (!danced(ta) && !danced(tb)) ready_max = std::max(ready_max, m);
      }
    }
    std::printf(
        "noise %.0f mm: %d-%d keyposes per performer unmerged; RMS motion between ready-pose keyposes at "
        "most %.1f mm, between danced keyposes at least %.1f mm (still_m %.0f mm)\n",
        noise_m * 1000, unmerged_min, unmerged_max, ready_max * 1000, danced_min * 1000,
        KeyposeOptions{}.still_m * 1000);
    EXPECT_LT(ready_max, KeyposeOptions{}.still_m);
    EXPECT_GT(danced_min, 2 * KeyposeOptions{}.still_m);
    EXPECT_GT(unmerged_max, 33);  // without the rule the ready pose is marked on several beats
  }
}

// The optimal selection with as many keyposes as the energy method finds (33): its rebuild error beside the
// energy keyposes' and as many uniform poses', and how many of them are the demo's holds. It rebuilds better
// than both on every performer, but it is not the method's keypose: the demo's transitions dip the knees
// midway, so a corner of the motion lies between the holds as well, and a rebuild gains from it as much.
TEST(KeyposesOnDemo, OptimalKeyposesRebuildBetterButMissMostHoldsPin) {
  const Demo& d = demo();
  AccuracyScores total;
  for (int p = 0; p < 8; ++p) {
    KeyposeOptions o;
    o.method = KeyposeMethod::kOptimal;
    auto k = extract_keyposes(d.motions[p], d.beats, o);
    ASSERT_TRUE(k.ok()) << k.error().message;
    ASSERT_EQ(k->keyposes.size(), 33u);  // as many as the energy method finds
    const AccuracyScores a = keypose_accuracy(d.truth_s[p], times_of(k->keyposes), kTolerance);
    auto energy = extract_keyposes(d.motions[p], d.beats);
    ASSERT_TRUE(energy.ok());
    auto e = interpolation_error(d.motions[p].positions, frames_of(energy->keyposes));
    auto opt = interpolation_error(d.motions[p].positions, frames_of(k->keyposes));
    ASSERT_TRUE(e.ok() && opt.ok());
    std::printf(
        "performer %d: optimal %d / %d correct; rebuild %.1f mm (optimal) %.1f (energy) %.1f (uniform)\n",
        p + 1, a.matched, a.extracted_count, opt->keypose_mm, e->keypose_mm, e->uniform_mm);
    EXPECT_LT(opt->keypose_mm, e->keypose_mm);
    EXPECT_LT(opt->keypose_mm, e->uniform_mm);
    total = pool_accuracy(total, a);
  }
  std::printf("optimal on the demo: precision %.3f recall %.3f\n", total.precision, total.recall);
  EXPECT_NEAR(total.precision, 0.23, 0.05);  // pin: measured 0.231 (61 of 264 holds)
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
    out.total = pool_accuracy(out.total, keypose_accuracy(truth, times, kTolerance));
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
