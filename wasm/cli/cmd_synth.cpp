// keypose synth: writes the built-in synthetic demo (one TRC per performer, the music as WAV, the ground
// truth).
#include <chrono>
#include <filesystem>
#include <string>
#include <type_traits>

#include "cli/cli_io.h"
#include "cli/commands.h"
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

// Parses the option's value into `target` when present; false on a malformed number.
template <typename T>
bool number_option(Args& args, const std::string& name, T& target) {
  const auto text = take_option(args, name);
  if (!text) return true;
  try {
    size_t used = 0;
    if constexpr (std::is_same_v<T, int>) {
      target = std::stoi(*text, &used);
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      if (!text->empty() && text->front() == '-') return false;
      target = std::stoull(*text, &used);
    } else {
      target = std::stod(*text, &used);
    }
    return used == text->size();
  } catch (...) {
    return false;
  }
}

int run_synth(const Args& input) {
  Args args = input;
  const auto out_dir = take_option(args, "--out");
  SynthOptions options;
  double noise_mm = options.marker_noise_m * 1000;
  const bool parsed =
      number_option(args, "--performers", options.performers) &&
      number_option(args, "--cycles", options.cycles) && number_option(args, "--seed", options.seed) &&
      number_option(args, "--fps", options.fps) &&
      number_option(args, "--keyposes", options.keyposes_per_cycle) &&
      number_option(args, "--beats-per-keypose", options.beats_per_keypose) &&
      number_option(args, "--start-bpm", options.start_bpm) &&
      number_option(args, "--end-bpm", options.end_bpm) && number_option(args, "--noise-mm", noise_mm);
  if (!parsed || !out_dir || out_dir->empty() || !args.empty()) return usage_error(kUsage);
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
