#include "bindings/option_declarations.h"

#include <string>

namespace keypose::bindings {
namespace {

void declare_thresholds(OptionReader& options, const std::string& curve, CandidateOptions& c) {
  options.number((curve + "Prime").c_str(), c.prime_threshold, Range::at_least(0))
      .number((curve + "Height").c_str(), c.height_threshold, Range::at_least(0))
      .number((curve + "DistanceS").c_str(), c.distance_s, Range::at_least(0))
      .number((curve + "IntervalS").c_str(), c.interval_s, Range::at_least(0));
}

}  // namespace

void declare_keypose_options(OptionReader& options, KeyposeOptions& o) {
  declare_thresholds(options, "global", o.global);
  declare_thresholds(options, "local", o.local);
  options
      .choice("weights", o.energy.weights,
              {{"uniform", EnergyWeights::kUniform}, {"mass", EnergyWeights::kMass}})
      .number("stillM", o.still_m, Range::at_least(0))
      .choice("method", o.method, {{"energy", KeyposeMethod::kEnergy}, {"optimal", KeyposeMethod::kOptimal}})
      .integer("count", o.optimal.count, Range::at_least(0))
      .number("budgetMm", o.optimal.budget_mm, Range::at_least(0));
}

void declare_tempo_options(OptionReader& options, TempoOptions& o) {
  options.number("minBpm", o.min_bpm, Range::above(0))
      .number("maxBpm", o.max_bpm, Range::above(0))
      .number("priorBpm", o.prior_bpm, Range::above(0))
      .number("priorOctaves", o.prior_octaves);  // <= 0 switches the prior off
}

void declare_sweep_options(OptionReader& options, SweepOptions& o) {
  options.numbers("primes", o.primes, Range::at_least(0))
      .numbers("heights", o.heights, Range::at_least(0))
      .numbers("heightsAtBasePrime", o.heights_at_base_prime, Range::at_least(0))
      .number("toleranceS", o.tolerance_s, Range::at_least(0));
}

}  // namespace keypose::bindings
