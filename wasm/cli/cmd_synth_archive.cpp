// keypose synth-archive --takes N --out DIR [--seconds 60] [--fps 120] [--seed S] [--jobs J]: N distinct
// synthetic dances (core/synth/archive_take_options.h), each DIR/dance-NNNN.trc with its music
// DIR/dance-NNNN.wav (found beside the take by `index build`) and ground truth DIR/dance-NNNN.truth.json.
// Prints {"out", "takes", "seconds", "fps", "seed", "bytes", "synth_s"}.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_io.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "core/io/write_trc.h"
#include "core/io/write_wav.h"
#include "core/synth/archive_take_options.h"
#include "core/synth/synthesize_dance.h"
#include "core/synth/truth_json.h"

namespace keypose::cli {
namespace {

const char* const kUsage =
    "synth-archive --takes N --out DIR [--seconds 60] [--fps 120] [--seed 1] [--jobs J (default: all cores)]";

std::string take_stem(int index, int takes) {
  const int width = std::max<int>(4, static_cast<int>(std::to_string(takes).size()));
  std::string number = std::to_string(index + 1);
  return "dance-" + std::string(width - std::min<int>(width, static_cast<int>(number.size())), '0') + number;
}

// Writes take `index`'s three files; the bytes written, or the error.
Result<std::uint64_t> write_archive_take(const std::filesystem::path& dir, const SynthArchiveOptions& archive,
                                         int index, int takes) {
  auto dance = synthesize_dance(synth_archive_take_options(archive, index));
  if (!dance) return dance.error();
  const std::string stem = take_stem(index, takes);
  TrcWriteOptions trc;
  trc.file_name = stem + ".trc";
  trc.decimals = 2;  // 10 µm: far below the synthetic 1 mm marker noise, and a third smaller file
  const std::string motion = write_trc(dance->performers.front(), trc);
  const std::vector<std::uint8_t> wav = write_wav(dance->music);
  const std::string truth = truth_json(*dance).dump(1) + "\n";
  for (const auto& [name, bytes] :
       {std::pair{stem + ".trc", std::string_view(motion)},
        std::pair{stem + ".wav", std::string_view(reinterpret_cast<const char*>(wav.data()), wav.size())},
        std::pair{stem + ".truth.json", std::string_view(truth)}})
    if (auto ok = write_file_text((dir / name).string(), std::string(bytes)); !ok) return ok.error();
  return static_cast<std::uint64_t>(motion.size() + wav.size() + truth.size());
}

int run_synth_archive(const Args& args) {
  std::optional<std::string> out_dir;
  int takes = 0;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  SynthArchiveOptions archive;
  Options parser("synth-archive", kUsage);
  parser.integer("--takes", takes, "how many takes (distinct dances)", {1, 1000000})
      .required()
      .text("--out", out_dir, "the directory to write into")
      .required()
      .number("--seconds", archive.seconds, "length of each take, s", {5, 1200})
      .number("--fps", archive.fps, "motion frame rate", {1, 1000})
      .integer("--seed", archive.seed, "the archive's random seed")
      .integer("--jobs", jobs, "takes written in parallel", {1, 256});
  if (auto exit = parser.parse(args)) return *exit;
  if (out_dir->empty()) return parser.fail("--out is empty");

  std::error_code ec;
  std::filesystem::create_directories(*out_dir, ec);
  if (ec)
    return print_error(make_error(ErrorCode::kIoError, *out_dir + ": cannot create (" + ec.message() + ")"));
  const std::filesystem::path dir(*out_dir);

  const auto start = std::chrono::steady_clock::now();
  std::atomic<int> next{0};
  std::atomic<std::uint64_t> bytes{0};
  std::mutex error_mutex;
  std::optional<Error> first_error;
  auto work = [&] {
    for (int i = next++; i < takes; i = next++) {
      auto written = write_archive_take(dir, archive, i, takes);
      if (written) {
        bytes += *written;
        continue;
      }
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!first_error) first_error = written.error();
      next = takes;  // stop the others: an archive with a hole is not what was asked for
    }
  };
  std::vector<std::thread> workers;
  for (int j = 0; j < std::min(jobs, takes); ++j) workers.emplace_back(work);
  for (auto& w : workers) w.join();
  if (first_error) return print_error(*first_error);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return print_json({{"out", *out_dir},
                     {"takes", takes},
                     {"seconds", archive.seconds},
                     {"fps", archive.fps},
                     {"seed", archive.seed},
                     {"bytes", bytes.load()},
                     {"synth_s", seconds}});
}

const CommandRegistration kRegistration{"synth-archive", kUsage, run_synth_archive};

}  // namespace
}  // namespace keypose::cli
