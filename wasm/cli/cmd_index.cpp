// keypose index build INPUT... --out ARCHIVE.sqlite [--jobs N] [--shard I/N] [--mapping FILE]...
//                      [--method energy|optimal] [--count K | --budget-mm B]
// keypose index merge SHARD.sqlite... --out ARCHIVE.sqlite
// build: every take of the inputs (folders read recursively, CSV or JSON Lines manifests, motion files)
// through the app's pipeline (core/archive/index_take.h) into an SQLite archive (docs/archive-schema.md), in
// parallel, each take committed on its own, resuming where an earlier run stopped; --shard (or a Slurm job
// array's SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT) indexes the takes whose path hash falls to shard I of
// N. Prints one JSON line: {"indexed", "skipped", "failed", "keyposes", "seconds", "takes", "shard", "jobs",
// "out", "interrupted"} (a progress bar on stderr when it is a terminal). merge: shards into one archive;
// prints
// {"shards", "takes", "keyposes", "errors", "seconds", "out"}. search: cli/search_archive.h.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/archive_db.h"
#include "cli/cli_io.h"
#include "cli/commands.h"
#include "cli/fnv1a_hash.h"
#include "cli/list_archive_inputs.h"
#include "cli/merge_archives.h"
#include "cli/options.h"
#include "cli/run_index_build.h"
#include "cli/search_archive.h"
#include "core/archive/descriptor_blob.h"
#include "core/body/body_model.h"
#include "core/body/read_mapping_json.h"
#include "core/io/bytes.h"

namespace keypose {
extern const char* const kDefaultsJson;   // shared/defaults.json, embedded (core/defaults)
extern const char* const kBodyModelJson;  // shared/body-model.json, embedded (core/body)
}  // namespace keypose

namespace keypose::cli {
namespace {

constexpr const char* kUsage =
    "index build INPUT... --out ARCHIVE.sqlite [--jobs N] [--shard I/N] [--mapping FILE]... "
    "[--method energy|optimal] [--count K | --budget-mm B]   |   index merge SHARD.sqlite... --out "
    "ARCHIVE.sqlite   |   index search ARCHIVE.sqlite (--take PATH --time S | --pose FILE) [-k 10] "
    "[--mirror] "
    "[--exclude-take] [--body whole|upper|lower] [--descriptor positions|relational]";

std::atomic<bool> g_stop{false};
void on_interrupt(int) {
  g_stop = true;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int print_line(const nlohmann::json& doc) {
  std::printf("%s\n", doc.dump().c_str());
  return 0;
}

// "I/N" with 0 ≤ I < N; false when it is not.
bool parse_shard(const std::string& text, int& index, int& count) {
  const auto slash = text.find('/');
  return slash != std::string::npos && parse_integer(text.substr(0, slash), index) &&
         parse_integer(text.substr(slash + 1), count) && count >= 1 && index >= 0 && index < count;
}

// Slurm numbers an array's tasks from its first index (--array=1-4 runs 1..4): the shard is the offset.
std::optional<std::string> slurm_shard() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) return std::nullopt;
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  int i = 0, first = 0;
  if (!parse_integer(id, i) || (min && !parse_integer(min, first))) return std::string(id) + "/" + count;
  return std::to_string(i - first) + "/" + count;
}

nlohmann::json descriptor_meta() {
  nlohmann::json markers = nlohmann::json::array();
  for (int m : pose_descriptor_markers()) markers.push_back(body_model().markers[m].name);
  return {{"encoding", "int16 little-endian, value = round(coordinate × scale)"},
          {"scale", kDescriptorBlobScale},
          {"unit", "body heights (takes.height_m)"},
          {"axes", "x the performer's right, y the pelvis's front, z up; origin the waist centre"},
          {"markers", markers}};
}

int run_build(const Args& args) {
  std::optional<std::string> out, shard_text;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::string> inputs, mapping_files;
  IndexRunOptions run;
  KeyposeOptions& keyposes = run.core.keyposes;
  std::string method = keypose_method_name(keyposes.method);
  Options parser("index build", kUsage);
  parser.text("--out", out, "the archive to write (SQLite; created, or resumed when it exists)")
      .required()
      .integer("--jobs", jobs, "takes analysed in parallel (default: every core)", {1, 1024})
      .text("--shard", shard_text,
            "I/N: only the takes whose path hash mod N is I (default: the Slurm array's)")
      .list("--mapping", mapping_files, "a mapping fix (the app's export) for the rig of its signature")
      .choice("--method", method, {"energy", "optimal"}, "keypose method")
      .integer("--count", keyposes.optimal.count, "optimal: K keyposes (0: by --budget-mm)", {0})
      .number("--budget-mm", keyposes.optimal.budget_mm, "optimal: the largest RMS rebuild error, mm", {0})
      .positionals(inputs, 1);
  if (auto exit = parser.parse(args)) return *exit;
  if (method != "optimal" && (parser.given("--count") || parser.given("--budget-mm")))
    return parser.fail("--count and --budget-mm go with --method optimal");
  if (parser.given("--count") && parser.given("--budget-mm"))
    return parser.fail("--count and --budget-mm exclude each other");
  keyposes.method = method == "optimal" ? KeyposeMethod::kOptimal : KeyposeMethod::kEnergy;
  if (!shard_text) shard_text = slurm_shard();
  int shard = 0, shards = 1;
  if (shard_text && !parse_shard(*shard_text, shard, shards))
    return parser.fail("--shard: '" + *shard_text + "' is not I/N with 0 <= I < N");

  nlohmann::json mapping_hashes = nlohmann::json::array();
  for (const std::string& file : mapping_files) {
    auto bytes = read_file_bytes(file);
    if (!bytes) return print_error(bytes.error());
    auto fix = read_mapping_json(*bytes);
    if (!fix) return print_error(make_error(fix.error().code, file + ": " + fix.error().message));
    const nlohmann::json doc = nlohmann::json::parse(bytes->begin(), bytes->end(), nullptr, false);
    std::string signature;
    if (doc.is_object() && doc.contains("signature") && doc["signature"].is_string())
      signature = doc["signature"].get<std::string>();
    run.mappings.push_back({signature, std::move(*fix)});
    mapping_hashes.push_back(hex64(fnv1a_64(ByteView(*bytes).text())));
  }
  // Everything that shapes the rows: a take indexed otherwise is indexed again.
  const nlohmann::json options_doc = {{"schema_version", kArchiveSchemaVersion},
                                      {"core_version", KEYPOSE_VERSION},
                                      {"defaults", hex64(fnv1a_64(kDefaultsJson))},
                                      {"body_model", hex64(fnv1a_64(kBodyModelJson))},
                                      {"method", method},
                                      {"count", keyposes.optimal.count},
                                      {"budget_mm", keyposes.optimal.budget_mm},
                                      {"mappings", mapping_hashes},
                                      {"descriptor_scale", kDescriptorBlobScale}};
  run.options_hash = hex64(fnv1a_64(options_doc.dump()));

  const auto start = std::chrono::steady_clock::now();
  auto listed = list_archive_inputs(inputs);
  if (!listed) return print_error(listed.error());
  std::vector<ArchiveInput> mine;
  for (auto& input : *listed)
    if (fnv1a_64(input.key) % static_cast<std::uint64_t>(shards) == static_cast<std::uint64_t>(shard))
      mine.push_back(std::move(input));

  auto db = ArchiveDb::open(*out);
  if (!db) return print_error(db.error());
  if (auto ok = db->set_meta({{"schema_version", std::to_string(kArchiveSchemaVersion)},
                              {"core_version", KEYPOSE_VERSION},
                              {"options", options_doc.dump()},
                              {"options_hash", run.options_hash},
                              {"descriptor", descriptor_meta().dump()}});
      !ok)
    return print_error(ok.error());

  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  auto counts = run_index_build(*db, mine, run, jobs, g_stop);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!counts) return print_error(counts.error());
  if (auto ok = db->finish(); !ok) return print_error(ok.error());
  print_line({{"indexed", counts->indexed},
              {"skipped", counts->skipped},
              {"failed", counts->failed},
              {"not_takes", counts->not_takes},
              {"keyposes", counts->keyposes},
              {"seconds", seconds_since(start)},
              {"takes", mine.size()},
              {"shard", std::to_string(shard) + "/" + std::to_string(shards)},
              {"jobs", jobs},
              {"out", *out},
              {"interrupted", counts->interrupted}});
  return counts->interrupted ? 130 : 0;
}

int run_merge(const Args& args) {
  std::optional<std::string> out;
  std::vector<std::string> shards;
  Options parser("index merge", kUsage);
  parser.text("--out", out, "the merged archive (created, or added to)").required().positionals(shards, 1);
  if (auto exit = parser.parse(args)) return *exit;
  for (const std::string& s : shards)
    if (s == *out) return parser.fail("--out '" + s + "' is also a shard to merge");
  const auto start = std::chrono::steady_clock::now();
  auto db = ArchiveDb::open(*out);
  if (!db) return print_error(db.error());
  auto counts = merge_archives(shards, *db);
  if (!counts) return print_error(counts.error());
  if (auto ok = db->finish(); !ok) return print_error(ok.error());
  return print_line({{"shards", counts->shards},
                     {"takes", counts->takes},
                     {"keyposes", counts->keyposes},
                     {"errors", counts->errors},
                     {"seconds", seconds_since(start)},
                     {"out", *out}});
}

int run_index(const Args& args) {
  if (!args.empty() && args[0] == "build") return run_build(Args(args.begin() + 1, args.end()));
  if (!args.empty() && args[0] == "merge") return run_merge(Args(args.begin() + 1, args.end()));
  if (!args.empty() && args[0] == "search") return run_index_search(Args(args.begin() + 1, args.end()));
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::printf("usage: keypose %s\n", kUsage);
    return 0;
  }
  return usage_error(kUsage, args.empty()
                                 ? "index needs build, merge or search"
                                 : "index: unknown subcommand '" + args[0] + "' (build, merge or search)");
}

const CommandRegistration kRegistration{"index", kUsage, run_index};

}  // namespace
}  // namespace keypose::cli
