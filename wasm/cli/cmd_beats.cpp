// keypose beats AUDIO [--min-bpm X] [--max-bpm Y] [--prior-bpm Z] [--tracker dp|pulse] [--reference FILE]
// keypose beats --from-motion MOCAP [same options]: the grid of a take without music, from its motion.
// Prints {"tempo_bpm", "beats": [s...], "confidence": [...], "source": "music"|"motion"}; with --reference (a
// beat annotation file) also "scores" (mir_eval F-measure, CMLt, AMLt; beats before 5 s ignored).
#include <chrono>
#include <optional>
#include <string>

#include "cli/cli_io.h"
#include "cli/commands.h"
#include "cli/read_audio.h"
#include "cli/read_take_file.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/bytes.h"
#include "core/keypose/compute_energy.h"
#include "core/rhythm/beat_scores.h"
#include "core/rhythm/beats_from_motion.h"
#include "core/rhythm/read_beat_annotations.h"
#include "core/rhythm/track_beats.h"

namespace keypose::cli {
namespace {

constexpr const char* kUsage =
    "beats (AUDIO | --from-motion MOCAP) [--min-bpm X] [--max-bpm Y] [--prior-bpm Z] [--prior-octaves S] "
    "[--harmonic-weight H] "
    "[--tightness T] [--refine-share R] [--latency S] [--log-gain G] [--max-hz F] [--analysis-rate HZ] "
    "[--window N] [--hop N] [--tracker dp|pulse] "
    "[--reference BEATS_FILE]";

bool parse_number(const std::optional<std::string>& text, double& out) {
  if (!text) return true;
  try {
    size_t used = 0;
    out = std::stod(*text, &used);
    return used == text->size();
  } catch (...) {
    return false;
  }
}

int run_beats(const Args& raw_args) {
  Args args = raw_args;
  BeatTrackOptions options;
  double window = options.onset.window_size, hop = options.onset.hop_size;
  if (!parse_number(take_option(args, "--min-bpm"), options.tempo.min_bpm) ||
      !parse_number(take_option(args, "--max-bpm"), options.tempo.max_bpm) ||
      !parse_number(take_option(args, "--prior-bpm"), options.tempo.prior_bpm) ||
      !parse_number(take_option(args, "--prior-octaves"), options.tempo.prior_octaves) ||
      !parse_number(take_option(args, "--harmonic-weight"), options.tempo.harmonic_weight) ||
      !parse_number(take_option(args, "--tightness"), options.tightness) ||
      !parse_number(take_option(args, "--refine-share"), options.refine_share) ||
      !parse_number(take_option(args, "--latency"), options.latency_s) ||
      !parse_number(take_option(args, "--log-gain"), options.onset.log_gain) ||
      !parse_number(take_option(args, "--max-hz"), options.onset.max_hz) ||
      !parse_number(take_option(args, "--analysis-rate"), options.onset.analysis_rate_hz) ||
      !parse_number(take_option(args, "--window"), window) || !parse_number(take_option(args, "--hop"), hop))
    return usage_error(kUsage);
  if (auto tracker = take_option(args, "--tracker")) {
    if (*tracker == "pulse") {
      options.tracker = BeatTracker::kPulseTrain;
    } else if (*tracker != "dp") {
      return usage_error(kUsage);
    }
  }
  options.onset.window_size = static_cast<int>(window);
  options.onset.hop_size = static_cast<int>(hop);
  const auto reference_path = take_option(args, "--reference");
  const auto mocap_path = take_option(args, "--from-motion");
  if (args.size() != (mocap_path ? 0u : 1u)) return usage_error(kUsage);

  Result<BeatGrid> grid = make_error(ErrorCode::kEmptyInput, "no input");
  double duration_s = 0;
  const auto start = std::chrono::steady_clock::now();
  if (mocap_path) {
    auto take = read_take_file(*mocap_path);
    if (!take) return print_error(take.error());
    auto motion = prepare_body_motion(*take);
    if (!motion) return print_error(motion.error());
    auto energy = compute_energy(*motion);
    if (!energy) return print_error(energy.error());
    duration_s = take->duration_s();
    grid = beats_from_motion(*energy, options);
  } else {
    auto audio = read_audio(args[0]);
    if (!audio) return print_error(audio.error());
    duration_s = audio->duration_s();
    grid = track_beats(*audio, options);
  }
  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!grid) return print_error(grid.error());

  nlohmann::json doc = {{"tempo_bpm", grid->tempo_bpm},   {"beats", grid->times_s},
                        {"confidence", grid->confidence}, {"source", beat_source_name(grid->source)},
                        {"duration_s", duration_s},       {"analysis_ms", elapsed_ms}};
  if (reference_path) {
    auto bytes = read_file_bytes(*reference_path);
    if (!bytes) return print_error(bytes.error());
    auto reference = read_beat_annotations(ByteView(*bytes).text());
    if (!reference) return print_error(reference.error());
    const BeatScores s = beat_scores(*reference, grid->times_s);
    doc["scores"] = {{"f_measure", s.f_measure},
                     {"cmlt", s.cmlt},
                     {"amlt", s.amlt},
                     {"reference_beats", s.reference_count},
                     {"estimated_beats", s.estimated_count}};
  }
  return print_json(doc);
}

}  // namespace

const CommandRegistration kRegistration{"beats", kUsage, run_beats};

}  // namespace keypose::cli
