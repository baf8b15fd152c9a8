// keypose synth: writes the built-in synthetic demo (one TRC per performer, the music as WAV, the ground
// truth).
#include <chrono>
#include <filesystem>
#include <string>

#include "cli/cli_io.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "core/io/write_trc.h"
#include "core/io/write_wav.h"
#include "core/synth/synthesize_dance.h"
#include "core/synth/truth_json.h"

namespace keypose::cli {
namespace {

const char* const kUsage =
    "synth --out DIR [--performers 8] [--cycles 4] [--seed 1] [--fps 60] [--keyposes 8] [--beats-per-keypose "
    "2] "
    "[--start-bpm 100] [--end-bpm 104] [--noise-mm 1]";

int run_synth(const Args& args) {
  std::optional<std::string> out_dir;
  SynthOptions options;
  double noise_mm = options.marker_noise_m * 1000;
  Options parser("synth", kUsage);
  parser.text("--out", out_dir, "the directory to write into")
      .required()
      .integer("--performers", options.performers, "virtual performers")
      .integer("--cycles", options.cycles, "cycles of the choreography")
      .integer("--seed", options.seed, "random seed")
      .number("--fps", options.fps, "motion frame rate")
      .integer("--keyposes", options.keyposes_per_cycle, "keyposes per cycle")
      .integer("--beats-per-keypose", options.beats_per_keypose, "keyposes on every n-th beat")
      .number("--start-bpm", options.start_bpm, "tempo of the first beat interval")
      .number("--end-bpm", options.end_bpm, "tempo of the last beat interval")
      .number("--noise-mm", noise_mm, "marker noise (standard deviation per coordinate, mm)", {0});
  if (auto exit = parser.parse(args)) return *exit;
  if (out_dir->empty()) return parser.fail("--out is empty");
  options.marker_noise_m = noise_mm / 1000;

  const auto start = std::chrono::steady_clock::now();
  auto dance = synthesize_dance(options);
  const double synth_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!dance) return print_error(dance.error());

  std::error_code ec;
  std::filesystem::create_directories(*out_dir, ec);
  if (ec)
    return print_error(make_error(ErrorCode::kIoError, *out_dir + ": cannot create (" + ec.message() + ")"));
  const std::filesystem::path dir(*out_dir);

  nlohmann::json files = nlohmann::json::array();
  auto write = [&](const std::string& name, const std::string& bytes) -> Result<bool> {
    auto ok = write_file_text((dir / name).string(), bytes);
    if (ok) files.push_back(name);
    return ok;
  };
  for (size_t p = 0; p < dance->performers.size(); ++p) {
    const std::string name = "performer-" + std::to_string(p + 1) + ".trc";
    TrcWriteOptions trc;
    trc.file_name = name;
    if (auto ok = write(name, write_trc(dance->performers[p], trc)); !ok) return print_error(ok.error());
  }
  if (!dance->music.samples.empty()) {
    const std::vector<std::uint8_t> wav = write_wav(dance->music);
    if (auto ok = write("music.wav", std::string(wav.begin(), wav.end())); !ok)
      return print_error(ok.error());
  }
  if (auto ok = write("truth.json", truth_json(*dance).dump(1) + "\n"); !ok) return print_error(ok.error());

  const Take& first = dance->performers.front();
  return print_json({{"out", *out_dir},
                     {"files", files},
                     {"duration_s", first.duration_s()},
                     {"frames", first.frame_count()},
                     {"fps", first.fps},
                     {"performers", dance->performers.size()},
                     {"beats", dance->beats.times_s.size()},
                     {"tempo_bpm", dance->beats.tempo_bpm},
                     {"keyposes_per_performer", dance->truth.performers.front().keypose_frames.size()},
                     {"synth_ms", synth_ms}});
}

const CommandRegistration kRegistration{"synth", kUsage, run_synth};

}  // namespace
}  // namespace keypose::cli
