// The archive index's SQLite file (docs/archive-schema.md): its schema, one take (or one failure) written per
// transaction, and what earlier runs left, for resuming. SQLite is Debian's libsqlite3; the browser opens the
// same file with @sqlite.org/sqlite-wasm.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/result.h"

struct sqlite3;

namespace keypose::cli {

constexpr int kArchiveSchemaVersion = 1;  // PRAGMA user_version and meta.schema_version

struct KeyposeRow {
  int ordinal = 0;  // 0-based, in time order within the take
  double time_s = 0;
  int frame = 0;
  int beat = 0;
  int bar = 0;
  int count = 0;
  std::string method;  // "energy" | "optimal"
  std::string source;  // "global" | "local" | "optimal"
  double confidence = 0;
  std::vector<std::uint8_t> descriptor;  // core/archive/descriptor_blob.h
  std::vector<std::uint8_t> mirrored;
};

struct TakeRow {
  std::int64_t id = 0;  // take_id_for_path(path)
  std::string path;
  std::string content_hash;
  std::string options_hash;
  std::string metadata = "{}";  // JSON object
  std::string music;            // "" for none
  std::string format;
  double fps = 0;
  int frames = 0;
  double duration_s = 0;
  int markers_found = 0;
  std::string rig;
  std::string mapping = "{}";  // JSON
  double height_m = 0;
  std::string beats_source;
  int beat_count = 0;
  double tempo_bpm = 0;
  int beats_per_bar = 0;
  double meter_confidence = 0;
  std::string warnings = "[]";  // JSON array
  std::vector<KeyposeRow> keyposes;
};

// A keypose as a search reads it back (`keypose index search`): its take, when it is in the take, and its
// descriptor blob (core/archive/descriptor_blob.h).
struct StoredKeypose {
  std::string take;  // takes.path
  double time_s = 0;
  int bar = 0;
  int count = 0;
  std::vector<std::uint8_t> descriptor;
};

struct ErrorRow {
  std::string path;
  std::string content_hash;  // "" when the file could not be read
  std::string options_hash;
  std::string code;
  std::string message;
};

// What an earlier run stored for a path: a take or a failure, with the hashes it was made from.
struct StoredState {
  std::string content_hash;
  std::string options_hash;
};

// A take's id: FNV-1a 64 of its path with the top bit cleared (SQLite integers are signed), so the same
// take has the same id whatever the order, the jobs or the shards that indexed it.
std::int64_t take_id_for_path(const std::string& path);

class ArchiveDb {
 public:
  // Opens (creating it and its schema when new) the archive. kIoError when SQLite cannot open it,
  // kUnsupportedFormat when it is not a keypose archive or has another schema version.
  static Result<ArchiveDb> open(const std::string& path);
  // An existing archive, to read (a shard to merge): kIoError when it is missing, kUnsupportedFormat as open.
  // Nothing about the file changes.
  static Result<ArchiveDb> open_to_read(const std::string& path);
  ArchiveDb(ArchiveDb&&) noexcept;
  ArchiveDb& operator=(ArchiveDb&&) noexcept;
  ~ArchiveDb();

  // meta rows (key → value), replaced.
  Result<bool> set_meta(const std::map<std::string, std::string>& values);
  Result<std::map<std::string, std::string>> meta() const;
  // Every path with a take or an error row.
  Result<std::map<std::string, StoredState>> stored_states() const;
  // In one transaction: the path's earlier rows go, the new ones come.
  Result<bool> write_take(const TakeRow& take);
  Result<bool> write_error(const ErrorRow& error);
  // Leaves one self-contained file (the write-ahead log folded in), as the browser needs it.
  Result<bool> finish();
  // Rows in one of the archive's tables (takes, keyposes, errors, meta).
  Result<long long> row_count(const std::string& table) const;
  // Every keypose, by take path then ordinal.
  Result<std::vector<StoredKeypose>> keyposes() const;
  // SQL for the merge (merge_archives.h); what SQLite says when it fails.
  Result<bool> exec(const std::string& sql);

 private:
  explicit ArchiveDb(sqlite3* db, std::string path);
  Error sqlite_error(const std::string& what) const;
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace keypose::cli
