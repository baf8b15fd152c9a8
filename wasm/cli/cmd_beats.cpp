// keypose beats AUDIO [--min-bpm X] [--max-bpm Y] [--prior-bpm Z] [--tracker auto|dp|varying|pulse]
// [--reference FILE] [--meter auto|2|3|4] keypose beats --from-motion MOCAP [same options]: the grid of a
// take without music, from its motion. Prints {"tempo_bpm", "beats": [s...], "confidence": [...], "source":
// "music"|"motion", "meter": {"beats_per_bar", "downbeat_phase", "confidence"}, "bars": [...], "counts":
// [...]} (each beat's bar and count; --meter fixes the bar length, its downbeat still found from the music);
// with
// --reference (a beat annotation file) also "scores" (mir_eval F-measure, CMLt, AMLt; beats before 5 s
// ignored).
#include <chrono>
#include <optional>
#include <string>

#include "cli/cli_io.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/read_audio.h"
#include "cli/read_take_file.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/bytes.h"
#include "core/keypose/compute_energy.h"
#include "core/rhythm/beat_scores.h"
#include "core/rhythm/beats_from_motion.h"
#include "core/rhythm/count_beats.h"
#include "core/rhythm/estimate_meter.h"
#include "core/rhythm/meter_from_motion.h"
#include "core/rhythm/read_beat_annotations.h"
#include "core/rhythm/track_beats.h"

namespace keypose::cli {
namespace {

constexpr const char* kUsage =
    "beats (AUDIO | --from-motion MOCAP) [--min-bpm X] [--max-bpm Y] [--prior-bpm Z] [--prior-octaves S] "
    "[--harmonic-weight H] "
    "[--tightness T] [--refine-share R] [--latency S] [--log-gain G] [--max-hz F] [--analysis-rate HZ] "
    "[--window N] [--hop N] [--tracker auto|dp|varying|pulse] "
    "[--reference BEATS_FILE] [--meter auto|2|3|4]";

int run_beats(const Args& args) {
  BeatTrackOptions options;
  std::string tracker = "auto", meter_choice = "auto";
  std::optional<std::string> reference_path, mocap_path;
  std::vector<std::string> audio;
  Options parser("beats", kUsage);
  parser.number("--min-bpm", options.tempo.min_bpm, "slowest tempo considered")
      .number("--max-bpm", options.tempo.max_bpm, "fastest tempo considered")
      .number("--prior-bpm", options.tempo.prior_bpm, "centre of the tempo prior")
      .number("--prior-octaves", options.tempo.prior_octaves, "width of the tempo prior in octaves")
      .number("--harmonic-weight", options.tempo.harmonic_weight, "weight of the tempo's harmonics")
      .number("--tightness", options.tightness, "how strictly beats keep the tempo")
      .number("--refine-share", options.refine_share, "share of a period a beat may move to its onset")
      .number("--latency", options.latency_s, "seconds added to every beat")
      .number("--log-gain", options.onset.log_gain, "log compression of the spectrogram")
      .number("--max-hz", options.onset.max_hz, "highest frequency of the onset envelope")
      .number("--analysis-rate", options.onset.analysis_rate_hz, "sample rate the audio is analysed at")
      .integer("--window", options.onset.window_size, "STFT window in samples", {1})
      .integer("--hop", options.onset.hop_size, "STFT hop in samples", {1})
      .choice("--tracker", tracker, {"auto", "dp", "varying", "pulse"},
              "auto: dp when the tempo is steady, else varying; dp: steady tempo; varying: tempo that moves; "
              "pulse: the dissertation's pulse train")
      .text("--reference", reference_path, "a beat annotation file to score against")
      .choice("--meter", meter_choice, {"auto", "2", "3", "4"},
              "beats per bar: auto (from the accents of the beats) or 2, 3, 4")
      .text("--from-motion", mocap_path, "a motion file: its beats from the motion, no audio")
      .positionals(audio, 0, 1);
  if (auto exit = parser.parse(args)) return *exit;
  if (audio.size() != (mocap_path ? 0u : 1u))
    return parser.fail(mocap_path ? "--from-motion takes no AUDIO"
                                  : "expected an AUDIO file or --from-motion MOCAP");
  if (tracker == "pulse") options.tracker = BeatTracker::kPulseTrain;
  if (tracker == "dp") options.tracker = BeatTracker::kDynamicProgramming;
  if (tracker == "varying") options.tracker = BeatTracker::kVaryingTempo;

  Result<BeatGrid> grid = make_error(ErrorCode::kEmptyInput, "no input");
  Result<Meter> meter = Meter{};
  MeterOptions meter_options = mocap_path ? motion_meter_options() : MeterOptions{};
  if (meter_choice != "auto") meter_options.fixed_beats_per_bar = std::stoi(meter_choice);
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
    if (grid) meter = meter_from_motion(*energy, grid->times_s, meter_options);
  } else {
    auto music = read_audio(audio[0]);
    if (!music) return print_error(music.error());
    duration_s = music->duration_s();
    auto onset = onset_strength(*music, options.onset);
    if (!onset) return print_error(onset.error());
    grid = track_beats(*onset, options);
    if (grid) meter = estimate_meter(*onset, grid->times_s, meter_options);
  }
  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!grid) return print_error(grid.error());
  if (!meter) return print_error(meter.error());
  auto counts =
      count_beats(static_cast<int>(grid->times_s.size()), meter->beats_per_bar, meter->downbeat_phase);
  if (!counts) return print_error(counts.error());

  nlohmann::json doc = {{"tempo_bpm", grid->tempo_bpm},   {"beats", grid->times_s},
                        {"confidence", grid->confidence}, {"source", beat_source_name(grid->source)},
                        {"duration_s", duration_s},       {"analysis_ms", elapsed_ms}};
  doc["meter"] = {{"beats_per_bar", meter->beats_per_bar},
                  {"downbeat_phase", meter->downbeat_phase},
                  {"confidence", meter->confidence}};
  doc["bars"] = counts->bars;
  doc["counts"] = counts->counts;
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
