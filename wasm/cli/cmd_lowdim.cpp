// keypose lowdim --dims K [--approach 1|2] [--phase 0.5] [--cycle 0] [--posture-only] [--keyposes
// energy|optimal]
//                [--music TAKE=AUDIO ...] [--range TAKE=START:END ...] TAKE...
// keypose lowdim --dims K [--approach 1|2] ... --synth [--performers 8]
// The low-dimensional motion experiment (dissertation 3.4-3.5): one cycle of each take normalised, eigen
// prototypes from the cycles' keyposes and from as many uniformly spaced poses, every frame of the cycles
// rebuilt with K' = 1..K components. Prints {"variance": {"keypose": [ρ_1..ρ_K], "uniform": [...]},
// "end_effector_error": {"keypose": [mm per take at K], "uniform": [...]}, "mean_marker_error_mm": {...},
// "takes": [{"name", "cycle": {"start", "end", "period", "score"}, "keypose_frames", "uniform_frames",
// "end_effector_error_by_dims": {"keypose": [K' = 1..K], "uniform": [...]}, "link_deviation": {...}}],
// "analysis_ms"}. Keyposes come from the energy method (or, with --keyposes optimal, the beat-aligned optimal
// selection, as many as the energy method finds) with beats from the music beside the take (same stem),
// from --music, else from the motion; --synth uses the demo's performers and ground-truth keyposes instead.
#include <algorithm>
#include <chrono>
#include <cmath>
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
#include "core/keypose/compute_energy.h"
#include "core/keypose/extract_keyposes.h"
#include "core/lowdim/compare_prototypes.h"
#include "core/rhythm/beats_from_motion.h"
#include "core/rhythm/track_beats.h"
#include "core/synth/synthesize_dance.h"

namespace keypose::cli {
namespace {

constexpr const char* kUsage =
    "lowdim --dims K [--approach 1|2] [--phase 0.5] [--cycle 0] [--posture-only] [--keyposes energy|optimal] "
    "[--music TAKE=AUDIO ...] "
    "[--range TAKE=START:END ...] (TAKE... | --synth [--performers 8])";

// Repeated `--name KEY=VALUE` values into a map; the first value without a key, if any.
std::optional<std::string> keyed_values(const std::vector<std::string>& values,
                                        std::map<std::string, std::string>& out) {
  for (const std::string& value : values) {
    const auto eq = value.rfind('=');
    if (eq == std::string::npos || eq == 0) return value;
    out[value.substr(0, eq)] = value.substr(eq + 1);
  }
  return std::nullopt;
}

Result<LowDimTake> take_from_file(const std::string& path, const std::optional<std::string>& music,
                                  const KeyposeOptions& keypose_options) {
  auto take = read_take_file(path);
  if (!take) return take.error();
  auto motion = prepare_body_motion(*take);
  if (!motion) return motion.error();
  const std::optional<std::string> audio_path = music ? music : find_audio_beside(path);
  Result<BeatGrid> beats = make_error(ErrorCode::kEmptyInput, "no beats");
  if (audio_path) {
    auto audio = read_audio(*audio_path);
    if (!audio) return audio.error();
    beats = track_beats(*audio);
    if (beats && !music) beats = beats_on_motion_clock(*beats, music_offset_beside(path));
  } else {
    auto energy = compute_energy(*motion);
    if (!energy) return energy.error();
    beats = beats_from_motion(*energy);
  }
  if (!beats) return make_error(beats.error().code, path + ": beats: " + beats.error().message);
  auto extracted = extract_keyposes(*motion, *beats, keypose_options);
  if (!extracted)
    return make_error(extracted.error().code, path + ": keyposes: " + extracted.error().message);
  LowDimTake out;
  out.name = path;
  out.positions = motion->positions.cast<double>();  // the model's arithmetic in double
  for (const Keypose& k : extracted->keyposes) out.keypose_frames.push_back(k.frame);
  std::sort(out.keypose_frames.begin(), out.keypose_frames.end());
  out.keypose_frames.erase(std::unique(out.keypose_frames.begin(), out.keypose_frames.end()),
                           out.keypose_frames.end());
  return out;
}

Result<std::vector<LowDimTake>> synth_takes(int performers) {
  SynthOptions o;
  o.music = false;
  o.performers = performers;
  auto dance = synthesize_dance(o);
  if (!dance) return dance.error();
  std::vector<LowDimTake> takes;
  for (size_t p = 0; p < dance->performers.size(); ++p) {
    auto motion = prepare_body_motion(dance->performers[p]);
    if (!motion) return motion.error();
    takes.push_back({dance->performers[p].subject, motion->positions.cast<double>(),
                     dance->truth.performers[p].keypose_frames, std::nullopt});
  }
  return takes;
}

nlohmann::json rounded(const std::vector<double>& values, double scale = 1e6) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values) out.push_back(std::round(v * scale) / scale);
  return out;
}

int run_lowdim(const Args& input) {
  int dims = 0, approach = 1, cycle = 0, performers = 8;
  bool synth = false, posture_only = false;
  KeyposeOptions keypose_options;  // shared/defaults.json's
  std::string keypose_method = keypose_method_name(keypose_options.method);
  LowDimOptions options;
  std::vector<std::string> music_values, range_values, args;
  Options parser("lowdim", kUsage);
  parser.integer("--dims", dims, "components K of the prototypes", {1})
      .required()
      .integer("--approach", approach, "1: joint prototype, 2: one per axis", {1, 2})
      .number("--phase", options.uniform_phase, "phase of the uniformly spaced poses in an interval")
      .integer("--cycle", cycle, "which cycle of each take", {0})
      .flag("--posture-only", posture_only, "normalise each frame (posture without travel)")
      .choice("--keyposes", keypose_method, {"energy", "optimal"},
              "the method that finds the prototype's keyposes")
      .list("--music", music_values, "TAKE=AUDIO: the music of a take")
      .list("--range", range_values, "TAKE=START:END: the frames of a take's cycle")
      .flag("--synth", synth, "the demo's performers and ground-truth keyposes instead of TAKE files")
      .integer("--performers", performers, "performers of the demo (with --synth)", {1})
      .positionals(args, 0);
  if (auto exit = parser.parse(input)) return *exit;
  keypose_options.method = keypose_method == "optimal" ? KeyposeMethod::kOptimal : KeyposeMethod::kEnergy;
  if (synth && parser.given("--keyposes"))
    return parser.fail("--keyposes does not go with --synth (the demo's keyposes are its ground truth)");
  std::map<std::string, std::string> music, ranges;
  if (auto bad = keyed_values(music_values, music))
    return parser.fail("--music: '" + *bad + "' is not TAKE=AUDIO");
  if (auto bad = keyed_values(range_values, ranges))
    return parser.fail("--range: '" + *bad + "' is not TAKE=START:END");
  if (parser.given("--performers") && !synth) return parser.fail("--performers goes with --synth");
  if (synth == !args.empty()) return parser.fail("give either TAKE files or --synth");
  options.approach = approach == 2 ? PrototypeApproach::kPerAxis : PrototypeApproach::kJoint;
  options.max_dims = dims;
  options.cycle_index = cycle;
  if (posture_only) options.normalize.frame = NormalizeFrame::kEachFrame;

  std::vector<LowDimTake> takes;
  if (synth) {
    auto demo = synth_takes(performers);
    if (!demo) return print_error(demo.error());
    takes = std::move(demo).value();
  } else {
    for (const std::string& path : args) {
      const auto m = music.find(path);
      auto take = take_from_file(
          path, m == music.end() ? std::nullopt : std::optional<std::string>(m->second), keypose_options);
      if (!take) return print_error(take.error());
      takes.push_back(std::move(take).value());
    }
  }
  for (LowDimTake& take : takes) {
    const auto r = ranges.find(take.name);
    if (r == ranges.end()) continue;
    const auto colon = r->second.find(':');
    CycleRange range;
    if (colon == std::string::npos || !parse_integer(r->second.substr(0, colon), range.start_frame) ||
        !parse_integer(r->second.substr(colon + 1), range.end_frame))
      return parser.fail("--range: '" + r->second + "' is not START:END (frames)");
    take.cycle = range;
  }

  const auto start = std::chrono::steady_clock::now();
  auto result = compare_prototypes(takes, options);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!result) return print_error(result.error());
  const PrototypeComparison& c = *result;
  const int k = c.max_dims;

  nlohmann::json per_take = nlohmann::json::array();
  std::vector<double> ee_k, ee_u, marker_k, marker_u;
  for (const TakeComparison& t : c.takes) {
    const DimsErrors& e = t.by_dims[k - 1];
    ee_k.push_back(e.keypose.end_effector_accumulated_mm);
    ee_u.push_back(e.uniform.end_effector_accumulated_mm);
    marker_k.push_back(e.keypose.marker_mean_mm);
    marker_u.push_back(e.uniform.marker_mean_mm);
    std::vector<double> by_k, by_u;
    for (const DimsErrors& d : t.by_dims) {
      by_k.push_back(d.keypose.end_effector_accumulated_mm);
      by_u.push_back(d.uniform.end_effector_accumulated_mm);
    }
    per_take.push_back(
        {{"name", t.name},
         {"cycle",
          {{"start", t.cycle.start_frame},
           {"end", t.cycle.end_frame},
           {"period", t.cycle_period},
           {"score", t.cycle_score}}},
         {"keypose_frames", t.keypose_frames},
         {"uniform_frames", t.uniform_frames},
         {"end_effector_error_by_dims", {{"keypose", rounded(by_k, 1e3)}, {"uniform", rounded(by_u, 1e3)}}},
         {"link_deviation", {{"keypose", e.keypose_link_deviation}, {"uniform", e.uniform_link_deviation}}}});
  }
  nlohmann::json variance = {{"keypose", rounded(c.rho_keypose)}, {"uniform", rounded(c.rho_uniform)}};
  if (options.approach == PrototypeApproach::kPerAxis) {
    nlohmann::json by_axis;
    const char* names[] = {"x", "y", "z"};
    const auto ak = explained_variance_by_axis(c.keypose_prototype);
    const auto au = explained_variance_by_axis(c.uniform_prototype);
    for (int a = 0; a < 3; ++a)
      by_axis[names[a]] = {{"keypose", rounded(std::vector<double>(ak[a].begin(), ak[a].begin() + k))},
                           {"uniform", rounded(std::vector<double>(au[a].begin(), au[a].begin() + k))}};
    variance["by_axis"] = by_axis;
  }
  return print_json(
      {{"dims", k},
       {"approach", approach},
       {"uniform_phase", options.uniform_phase},
       {"normalize", posture_only ? "each-frame" : "segment-start"},
       {"variance", variance},
       {"end_effector_error", {{"keypose", rounded(ee_k, 1e3)}, {"uniform", rounded(ee_u, 1e3)}}},
       {"mean_marker_error_mm", {{"keypose", rounded(marker_k, 1e3)}, {"uniform", rounded(marker_u, 1e3)}}},
       {"takes", per_take},
       {"analysis_ms", ms}});
}

}  // namespace

const CommandRegistration kRegistration{"lowdim", kUsage, run_lowdim};

}  // namespace keypose::cli
