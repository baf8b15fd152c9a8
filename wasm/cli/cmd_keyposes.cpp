// keypose keyposes MOCAP [--music AUDIO | --beats FILE | --beats-from-motion] [--method energy|optimal|speed]
//                        [--count K | --budget-mm E] (optimal: K keyposes, or the fewest within E mm RMS)
//                        [--weights uniform|mass] [--formula sum-of-norms|norm-of-sum] [--set name=value ...]
// Prints {"fps", "beats": [s], "beat_source", "energy": {"global": [...], "local": [...], "global_unit",
// "local_unit"}, "candidates": {"global": [frames], "local": [frames]} (speed method: one list per part),
// "keyposes": [{"frame", "time", "beat", "source"}], "analysis_ms"}. Energy is in threshold units (the curve
// divided by its unit, see core/keypose/find_candidates.h), so the thresholds can be drawn over it.
// Without a beat option: the audio file beside the take (same stem; wav, flac, ogg or mp3), else beats from
// the motion.
#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli_io.h"
#include "cli/commands.h"
#include "cli/find_audio_beside.h"
#include "cli/music_offset_beside.h"
#include "cli/options.h"
#include "cli/read_audio.h"
#include "cli/read_take_file.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/bytes.h"
#include "core/keypose/extract_keyposes.h"
#include "core/keypose/speed_keyposes.h"
#include "core/rhythm/beats_from_motion.h"
#include "core/rhythm/read_beat_annotations.h"
#include "core/rhythm/track_beats.h"

namespace keypose::cli {
namespace {

constexpr const char* kUsage =
    "keyposes MOCAP [--music AUDIO | --beats FILE | --beats-from-motion] [--method energy|optimal|speed] "
    "[--count K | --budget-mm E] "
    "[--weights uniform|mass] [--formula sum-of-norms|norm-of-sum] [--set name=value ...]  (names: "
    "global.prime global.height global.distance_s global.interval_s global.scale_level global.height_span_s, "
    "the same for local., speed.min_speed speed.max_speed speed.foot_moving speed.foot_length_m "
    "speed.distance_s speed.min_moving_parts, energy.smooth_sigma_s, smooth_sigma_s (motion))";

// Applies one --set name=value; what is wrong with it otherwise (an unknown name, a malformed number).
std::optional<std::string> apply_setting(const std::string& setting, KeyposeOptions& energy,
                                         SpeedKeyposeOptions& speed, PrepareOptions& prepare) {
  const auto eq = setting.find('=');
  if (eq == std::string::npos) return "--set: '" + setting + "' is not name=value";
  const std::string name = setting.substr(0, eq), text = setting.substr(eq + 1);
  if (name == "speed.min_moving_parts") {
    if (!parse_integer(text, speed.min_moving_parts)) return "--set: '" + text + "' is not a whole number";
    return std::nullopt;
  }
  double value = 0;
  if (!parse_number(text, value)) return "--set: '" + text + "' is not a number";
  std::map<std::string, double*> targets;
  for (auto [prefix, c] : {std::pair{"global.", &energy.global}, std::pair{"local.", &energy.local}}) {
    const std::string p = prefix;
    targets[p + "prime"] = &c->prime_threshold;
    targets[p + "height"] = &c->height_threshold;
    targets[p + "distance_s"] = &c->distance_s;
    targets[p + "interval_s"] = &c->interval_s;
    targets[p + "scale_level"] = &c->scale_level;
    targets[p + "height_span_s"] = &c->height_span_s;
  }
  targets["speed.min_speed"] = &speed.min_speed;
  targets["speed.max_speed"] = &speed.max_speed;
  targets["speed.foot_moving"] = &speed.foot_moving;
  targets["speed.foot_length_m"] = &speed.foot_length_m;
  targets["speed.distance_s"] = &speed.distance_s;
  targets["smooth_sigma_s"] = &prepare.smooth_sigma_s;
  targets["energy.smooth_sigma_s"] = &energy.energy.smooth_sigma_s;
  const auto it = targets.find(name);
  if (it == targets.end()) return "--set: unknown name '" + name + "' (the names are in the usage line)";
  *it->second = value;
  return std::nullopt;
}

std::vector<double> scaled(const std::vector<double>& curve, double unit) {
  std::vector<double> out;
  out.reserve(curve.size());
  for (double e : curve) out.push_back(e / unit);
  return out;
}

std::vector<int> frames_of(const std::vector<Candidate>& c) {
  std::vector<int> f;
  for (const auto& k : c) f.push_back(k.frame);
  return f;
}

nlohmann::json keyposes_json(const std::vector<Keypose>& keyposes) {
  nlohmann::json out = nlohmann::json::array();
  for (const Keypose& k : keyposes)
    out.push_back({{"frame", k.frame},
                   {"time", k.time_s},
                   {"beat", k.beat},
                   {"source", keypose_source_name(k.source)}});
  return out;
}

int run_keyposes(const Args& args) {
  std::optional<std::string> music, beats_file;
  bool from_motion = false;
  KeyposeOptions options;  // its defaults are shared/defaults.json's
  std::string method = keypose_method_name(options.method);
  std::string weights = options.energy.weights == EnergyWeights::kMass ? "mass" : "uniform";
  std::string formula = options.energy.formula == EnergyFormula::kNormOfSum ? "norm-of-sum" : "sum-of-norms";
  std::vector<std::string> settings, files;
  Options parser("keyposes", kUsage);
  parser.text("--music", music, "the take's music (else the audio file beside it)")
      .text("--beats", beats_file, "a beat annotation file")
      .flag("--beats-from-motion", from_motion, "beats from the motion, even with music beside the take")
      .choice("--method", method, {"energy", "optimal", "speed"},
              "keypose method (optimal: the near-beat poses that rebuild the motion best)")
      .integer("--count", options.optimal.count, "optimal: K keyposes (0: by --budget-mm)", {0})
      .number("--budget-mm", options.optimal.budget_mm, "optimal: the largest RMS rebuild error, mm", {0})
      .choice("--weights", weights, {"uniform", "mass"}, "marker weights of the energy")
      .choice("--formula", formula, {"sum-of-norms", "norm-of-sum"}, "energy formula")
      .list("--set", settings, "name=value: a threshold or smoothing setting")
      .positionals(files, 1, 1);
  if (auto exit = parser.parse(args)) return *exit;
  if (music.has_value() + beats_file.has_value() + from_motion > 1)
    return parser.fail("--music, --beats and --beats-from-motion exclude each other");
  if (method != "optimal" && (parser.given("--count") || parser.given("--budget-mm")))
    return parser.fail("--count and --budget-mm go with --method optimal");
  if (parser.given("--count") && parser.given("--budget-mm"))
    return parser.fail("--count and --budget-mm exclude each other");
  SpeedKeyposeOptions speed_options;
  PrepareOptions prepare;
  for (const std::string& setting : settings)
    if (auto error = apply_setting(setting, options, speed_options, prepare)) return parser.fail(*error);
  options.energy.weights = weights == "mass" ? EnergyWeights::kMass : EnergyWeights::kUniform;
  options.energy.formula = formula == "norm-of-sum" ? EnergyFormula::kNormOfSum : EnergyFormula::kSumOfNorms;
  const std::string mocap = files[0];

  auto take = read_take_file(mocap);
  if (!take) return print_error(take.error());
  auto motion = prepare_body_motion(*take, prepare);
  if (!motion) return print_error(motion.error());

  BeatGrid beats;
  std::optional<std::string> audio_path = music;
  if (!music && !beats_file && !from_motion) audio_path = find_audio_beside(mocap);
  if (beats_file) {
    auto bytes = read_file_bytes(*beats_file);
    if (!bytes) return print_error(bytes.error());
    auto times = read_beat_annotations(ByteView(*bytes).text());
    if (!times) return print_error(times.error());
    beats.times_s = std::move(*times);
    beats.confidence.assign(beats.times_s.size(), 1.0);
    beats.source = BeatSource::kFile;
  } else if (audio_path) {
    auto audio = read_audio(*audio_path);
    if (!audio) return print_error(audio.error());
    auto grid = track_beats(*audio);
    if (!grid) return print_error(grid.error());
    // Music found beside the take may start before the dance (the dataset says where): its beats move onto
    // the motion's clock. Music given with --music is taken as starting with the motion.
    beats = music ? std::move(*grid) : beats_on_motion_clock(*grid, music_offset_beside(mocap));
  }

  const auto start = std::chrono::steady_clock::now();
  auto energy = compute_energy(*motion, options.energy);
  if (!energy) return print_error(energy.error());
  if (beats.times_s.empty() && !beats_file) {
    auto grid = beats_from_motion(*energy);
    if (!grid) return print_error(grid.error());
    beats = std::move(*grid);
  }

  nlohmann::json doc = {{"fps", motion->fps},     {"frames", motion->positions.rows()},
                        {"beats", beats.times_s}, {"beat_source", beat_source_name(beats.source)},
                        {"method", method},       {"warnings", motion->warnings}};
  if (method != "speed") {
    options.method = method == "optimal" ? KeyposeMethod::kOptimal : KeyposeMethod::kEnergy;
    auto k = extract_keyposes(*motion, beats, options);
    if (!k) return print_error(k.error());
    doc["energy"] = {{"global", scaled(k->energy.global, k->global_unit)},
                     {"local", scaled(k->energy.local, k->local_unit)},
                     {"global_unit", k->global_unit},
                     {"local_unit", k->local_unit}};
    doc["candidates"] = {{"global", frames_of(k->global_candidates)},
                         {"local", frames_of(k->local_candidates)}};
    doc["keyposes"] = keyposes_json(k->keyposes);
    if (options.method == KeyposeMethod::kOptimal) doc["optimal_rms_mm"] = k->optimal_rms_mm;
  } else {
    auto k = speed_keyposes(*motion, beats, speed_options);
    if (!k) return print_error(k.error());
    const double gu = energy_unit(energy->global, options.global),
                 lu = energy_unit(energy->local, options.local);
    doc["energy"] = {{"global", scaled(energy->global, gu)},
                     {"local", scaled(energy->local, lu)},
                     {"global_unit", gu},
                     {"local_unit", lu}};
    doc["candidates"] = {{"left_hand", k->candidates[kLeftHand]},
                         {"right_hand", k->candidates[kRightHand]},
                         {"left_foot", k->candidates[kLeftFoot]},
                         {"right_foot", k->candidates[kRightFoot]},
                         {"center_of_mass", k->candidates[kCenterOfMass]}};
    doc["keyposes"] = keyposes_json(k->keyposes);
  }
  doc["analysis_ms"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return print_json(doc);
}

}  // namespace

const CommandRegistration kRegistration{"keyposes", kUsage, run_keyposes};

}  // namespace keypose::cli
