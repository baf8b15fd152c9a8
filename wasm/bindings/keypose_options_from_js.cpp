#include "bindings/keypose_options_from_js.h"

#include <string>

#include "bindings/js_convert.h"

namespace keypose::bindings {
namespace {

void read_thresholds(const val& options, const std::string& prefix, CandidateOptions& c) {
  c.prime_threshold = number_option(options, (prefix + "Prime").c_str(), c.prime_threshold);
  c.height_threshold = number_option(options, (prefix + "Height").c_str(), c.height_threshold);
  c.distance_s = number_option(options, (prefix + "DistanceS").c_str(), c.distance_s);
  c.interval_s = number_option(options, (prefix + "IntervalS").c_str(), c.interval_s);
}

}  // namespace

KeyposeOptions keypose_options_from_js(const val& options) {
  KeyposeOptions o;
  read_thresholds(options, "global", o.global);
  read_thresholds(options, "local", o.local);
  if (string_option(options, "weights", "uniform") == "mass") o.energy.weights = EnergyWeights::kMass;
  return o;
}

}  // namespace keypose::bindings
