#include "core/defaults/shared_defaults.h"

#include <cassert>
#include <string>

#include <nlohmann/json.hpp>

namespace keypose {

extern const char* const kDefaultsJson;

namespace {

KeyposeThresholdDefaults thresholds(const nlohmann::json& keypose, const std::string& curve) {
  KeyposeThresholdDefaults t;
  t.prime = keypose.at(curve + "Prime").get<double>();
  t.height = keypose.at(curve + "Height").get<double>();
  t.distance_s = keypose.at(curve + "DistanceS").get<double>();
  t.interval_s = keypose.at(curve + "IntervalS").get<double>();
  return t;
}

SharedDefaults parse_defaults() {
  const auto doc = nlohmann::json::parse(kDefaultsJson);
  const auto& keypose = doc.at("keypose");
  const auto& beats = doc.at("beats");
  const auto& sweep = doc.at("sweep");
  SharedDefaults d;
  d.global = thresholds(keypose, "global");
  d.local = thresholds(keypose, "local");
  const std::string weights = keypose.at("weights").get<std::string>();
  assert((weights == "uniform" || weights == "mass") && "defaults.json: weights must be uniform or mass");
  d.mass_weights = weights == "mass";
  d.still_m = keypose.at("stillM").get<double>();
  const std::string method = keypose.at("method").get<std::string>();
  assert((method == "energy" || method == "optimal") && "defaults.json: method must be energy or optimal");
  d.optimal_method = method == "optimal";
  d.optimal_count = keypose.at("count").get<int>();
  d.optimal_budget_mm = keypose.at("budgetMm").get<double>();
  d.min_bpm = beats.at("minBpm").get<double>();
  d.max_bpm = beats.at("maxBpm").get<double>();
  d.prior_bpm = beats.at("priorBpm").get<double>();
  d.prior_octaves = beats.at("priorOctaves").get<double>();
  d.sweep_primes = sweep.at("primes").get<std::vector<double>>();
  d.sweep_heights_at_base_prime = sweep.at("heightsAtBasePrime").get<std::vector<double>>();
  d.sweep_tolerance_s = sweep.at("toleranceS").get<double>();
  return d;
}

}  // namespace

const SharedDefaults& shared_defaults() {
  static const SharedDefaults defaults = parse_defaults();
  return defaults;
}

}  // namespace keypose
