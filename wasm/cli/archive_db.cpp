#include "cli/archive_db.h"

#include <sqlite3.h>

#include <utility>

#include "cli/fnv1a_hash.h"

namespace keypose::cli {
namespace {

// The schema (docs/archive-schema.md). Keyposes are keyed by (take_id, ordinal) without a rowid: a row is
// its columns and nothing more, which keeps a keypose under 1 KB.
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS takes (
  id INTEGER PRIMARY KEY,
  path TEXT NOT NULL UNIQUE,
  content_hash TEXT NOT NULL,
  options_hash TEXT NOT NULL,
  metadata TEXT NOT NULL,
  music TEXT,
  format TEXT NOT NULL,
  fps REAL NOT NULL,
  frames INTEGER NOT NULL,
  duration_s REAL NOT NULL,
  markers_found INTEGER NOT NULL,
  rig TEXT NOT NULL,
  mapping TEXT NOT NULL,
  height_m REAL NOT NULL,
  beats_source TEXT NOT NULL,
  beat_count INTEGER NOT NULL,
  tempo_bpm REAL NOT NULL,
  beats_per_bar INTEGER NOT NULL,
  meter_confidence REAL NOT NULL,
  warnings TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS keyposes (
  take_id INTEGER NOT NULL REFERENCES takes(id) ON DELETE CASCADE,
  ordinal INTEGER NOT NULL,
  time_s REAL NOT NULL,
  frame INTEGER NOT NULL,
  beat INTEGER NOT NULL,
  bar INTEGER NOT NULL,
  count INTEGER NOT NULL,
  method TEXT NOT NULL,
  source TEXT NOT NULL,
  confidence REAL NOT NULL,
  descriptor BLOB NOT NULL,
  mirrored BLOB NOT NULL,
  PRIMARY KEY (take_id, ordinal)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS errors (
  path TEXT PRIMARY KEY,
  content_hash TEXT NOT NULL,
  options_hash TEXT NOT NULL,
  code TEXT NOT NULL,
  message TEXT NOT NULL
) WITHOUT ROWID;
)sql";

// One prepared statement, finalised when it goes.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) {
    ok_ = sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) == SQLITE_OK;
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  bool ok() const { return ok_; }
  sqlite3_stmt* get() const { return stmt_; }
  Statement& bind(int i, const std::string& v) {
    ok_ = ok_ &&
          sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT) == SQLITE_OK;
    return *this;
  }
  Statement& bind(int i, double v) {
    ok_ = ok_ && sqlite3_bind_double(stmt_, i, v) == SQLITE_OK;
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    ok_ = ok_ && sqlite3_bind_int64(stmt_, i, v) == SQLITE_OK;
    return *this;
  }
  Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Statement& bind(int i, const std::vector<std::uint8_t>& v) {
    ok_ = ok_ &&
          sqlite3_bind_blob(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT) == SQLITE_OK;
    return *this;
  }
  Statement& bind_null(int i) {
    ok_ = ok_ && sqlite3_bind_null(stmt_, i) == SQLITE_OK;
    return *this;
  }
  // Runs a statement that returns no rows; false on failure.
  bool run() {
    if (!ok_) return false;
    const int rc = sqlite3_step(stmt_);
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
    return rc == SQLITE_DONE;
  }
  // The next row (true), or the end (false).
  bool step() { return ok_ && sqlite3_step(stmt_) == SQLITE_ROW; }
  std::string text(int column) const {
    const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
    return t ? std::string(t, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column))) : std::string();
  }

 private:
  sqlite3_stmt* stmt_ = nullptr;
  bool ok_ = false;
};

// An archive written by a later keypose: its rows may mean something this build does not know.
Error newer_schema(const std::string& path, int user_version) {
  return make_error(ErrorCode::kUnsupportedFormat,
                    path + ": the archive's schema version " + std::to_string(user_version) +
                        " is newer than this keypose knows (" + std::to_string(kArchiveSchemaVersion) +
                        "); open it with a newer keypose");
}

}  // namespace

std::int64_t take_id_for_path(const std::string& path) {
  return static_cast<std::int64_t>(fnv1a_64(path) & 0x7FFFFFFFFFFFFFFFull);
}

ArchiveDb::ArchiveDb(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
ArchiveDb::ArchiveDb(ArchiveDb&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), path_(other.path_) {}
ArchiveDb& ArchiveDb::operator=(ArchiveDb&& other) noexcept {
  std::swap(db_, other.db_);
  std::swap(path_, other.path_);
  return *this;
}
ArchiveDb::~ArchiveDb() {
  sqlite3_close(db_);
}

Error ArchiveDb::sqlite_error(const std::string& what) const {
  return make_error(ErrorCode::kIoError, path_ + ": " + what + " (SQLite: " + sqlite3_errmsg(db_) + ")");
}

Result<bool> ArchiveDb::exec(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) == SQLITE_OK) return true;
  const std::string text = message ? message : "unknown error";
  sqlite3_free(message);
  return make_error(ErrorCode::kIoError, path_ + ": " + text);
}

Result<ArchiveDb> ArchiveDb::open(const std::string& path) {
  sqlite3* handle = nullptr;
  if (sqlite3_open_v2(path.c_str(), &handle, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string message = handle ? sqlite3_errmsg(handle) : "out of memory";
    sqlite3_close(handle);
    return make_error(ErrorCode::kIoError, path + ": cannot open the archive (SQLite: " + message + ")");
  }
  ArchiveDb db(handle, path);
  sqlite3_busy_timeout(handle, 10000);
  // A take per transaction, each durable against a crash of this process (the log is in the OS's cache);
  // NORMAL skips the fsync per commit that only a power cut would need.
  int user_version = 0, table_count = 0;
  {  // the statements end before the journal mode may change
    Statement version(handle, "PRAGMA user_version");
    if (!version.step()) return make_error(ErrorCode::kUnsupportedFormat, path + ": not an SQLite database");
    user_version = sqlite3_column_int(version.get(), 0);
    Statement tables(handle, "SELECT count(*) FROM sqlite_master");
    table_count = tables.step() ? sqlite3_column_int(tables.get(), 0) : 0;
  }
  if (user_version > kArchiveSchemaVersion) return newer_schema(path, user_version);
  if (user_version != kArchiveSchemaVersion && (user_version != 0 || table_count != 0))
    return make_error(ErrorCode::kUnsupportedFormat, path + ": not a keypose archive of schema version " +
                                                         std::to_string(kArchiveSchemaVersion) +
                                                         " (PRAGMA user_version is " +
                                                         std::to_string(user_version) + ")");
  for (const std::string sql :
       {"PRAGMA journal_mode=WAL", "PRAGMA synchronous=NORMAL", "PRAGMA foreign_keys=ON"})
    if (auto ok = db.exec(sql); !ok) return ok.error();
  if (table_count == 0) {
    if (auto ok = db.exec(std::string("BEGIN;") + kSchema +
                          "PRAGMA user_version=" + std::to_string(kArchiveSchemaVersion) + ";COMMIT;");
        !ok)
      return ok.error();
  }
  return db;
}

Result<ArchiveDb> ArchiveDb::open_to_read(const std::string& path) {
  sqlite3* handle = nullptr;
  if (sqlite3_open_v2(path.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string message = handle ? sqlite3_errmsg(handle) : "out of memory";
    sqlite3_close(handle);
    return make_error(ErrorCode::kIoError, path + ": cannot open the archive (SQLite: " + message + ")");
  }
  ArchiveDb db(handle, path);
  Statement version(handle, "PRAGMA user_version");
  if (!version.step()) return make_error(ErrorCode::kUnsupportedFormat, path + ": not an SQLite database");
  const int user_version = sqlite3_column_int(version.get(), 0);
  if (user_version > kArchiveSchemaVersion) return newer_schema(path, user_version);
  if (user_version != kArchiveSchemaVersion)
    return make_error(ErrorCode::kUnsupportedFormat, path + ": not a keypose archive of schema version " +
                                                         std::to_string(kArchiveSchemaVersion) +
                                                         " (PRAGMA user_version is " +
                                                         std::to_string(user_version) + ")");
  return db;
}

Result<bool> ArchiveDb::set_meta(const std::map<std::string, std::string>& values) {
  if (auto ok = exec("BEGIN"); !ok) return ok;
  Statement insert(db_, "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)");
  for (const auto& [key, value] : values)
    if (!insert.bind(1, key).bind(2, value).run()) {
      static_cast<void>(exec("ROLLBACK"));
      return sqlite_error("cannot write meta");
    }
  return exec("COMMIT");
}

Result<std::map<std::string, std::string>> ArchiveDb::meta() const {
  Statement select(db_, "SELECT key, value FROM meta");
  if (!select.ok()) return sqlite_error("cannot read meta");
  std::map<std::string, std::string> out;
  while (select.step()) out[select.text(0)] = select.text(1);
  return out;
}

Result<std::map<std::string, StoredState>> ArchiveDb::stored_states() const {
  std::map<std::string, StoredState> out;
  for (const char* sql : {"SELECT path, content_hash, options_hash FROM takes",
                          "SELECT path, content_hash, options_hash FROM errors"}) {
    Statement select(db_, sql);
    if (!select.ok()) return sqlite_error("cannot read what is indexed");
    while (select.step()) out[select.text(0)] = {select.text(1), select.text(2)};
  }
  return out;
}

Result<bool> ArchiveDb::write_take(const TakeRow& t) {
  if (auto ok = exec("BEGIN"); !ok) return ok;
  auto fail = [&](const std::string& what) -> Result<bool> {
    const Error error = sqlite_error(what + " " + t.path);
    static_cast<void>(exec("ROLLBACK"));
    return error;
  };
  Statement forget_error(db_, "DELETE FROM errors WHERE path = ?");
  Statement forget_take(db_, "DELETE FROM takes WHERE path = ?");  // its keyposes go with it (cascade)
  if (!forget_error.bind(1, t.path).run() || !forget_take.bind(1, t.path).run())
    return fail("cannot replace the rows of");
  Statement insert(
      db_,
      "INSERT INTO takes (id, path, content_hash, options_hash, metadata, music, format, fps, frames, "
      "duration_s, markers_found, rig, mapping, height_m, beats_source, beat_count, tempo_bpm, "
      "beats_per_bar, meter_confidence, warnings) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  insert.bind(1, t.id).bind(2, t.path).bind(3, t.content_hash).bind(4, t.options_hash).bind(5, t.metadata);
  if (t.music.empty())
    insert.bind_null(6);
  else
    insert.bind(6, t.music);
  insert.bind(7, t.format).bind(8, t.fps).bind(9, t.frames).bind(10, t.duration_s).bind(11, t.markers_found);
  insert.bind(12, t.rig)
      .bind(13, t.mapping)
      .bind(14, t.height_m)
      .bind(15, t.beats_source)
      .bind(16, t.beat_count);
  insert.bind(17, t.tempo_bpm).bind(18, t.beats_per_bar).bind(19, t.meter_confidence).bind(20, t.warnings);
  if (!insert.run()) return fail("cannot insert the take");
  Statement keypose(
      db_,
      "INSERT INTO keyposes (take_id, ordinal, time_s, frame, beat, bar, count, method, source, "
      "confidence, descriptor, mirrored) VALUES (?,?,?,?,?,?,?,?,?,?,?,?)");
  for (const KeyposeRow& k : t.keyposes) {
    keypose.bind(1, t.id)
        .bind(2, k.ordinal)
        .bind(3, k.time_s)
        .bind(4, k.frame)
        .bind(5, k.beat)
        .bind(6, k.bar);
    keypose.bind(7, k.count).bind(8, k.method).bind(9, k.source).bind(10, k.confidence);
    keypose.bind(11, k.descriptor).bind(12, k.mirrored);
    if (!keypose.run()) return fail("cannot insert a keypose of");
  }
  return exec("COMMIT");
}

Result<bool> ArchiveDb::write_error(const ErrorRow& e) {
  if (auto ok = exec("BEGIN"); !ok) return ok;
  Statement forget_take(db_, "DELETE FROM takes WHERE path = ?");
  Statement insert(db_,
                   "INSERT OR REPLACE INTO errors (path, content_hash, options_hash, code, message) "
                   "VALUES (?,?,?,?,?)");
  if (!forget_take.bind(1, e.path).run() || !insert.bind(1, e.path)
                                                 .bind(2, e.content_hash)
                                                 .bind(3, e.options_hash)
                                                 .bind(4, e.code)
                                                 .bind(5, e.message)
                                                 .run()) {
    const Error error = sqlite_error("cannot record the failure of " + e.path);
    static_cast<void>(exec("ROLLBACK"));
    return error;
  }
  return exec("COMMIT");
}

Result<long long> ArchiveDb::row_count(const std::string& table) const {
  Statement count(db_, ("SELECT count(*) FROM " + table).c_str());
  if (!count.step()) return sqlite_error("cannot count the rows of " + table);
  return static_cast<long long>(sqlite3_column_int64(count.get(), 0));
}

Result<std::vector<StoredKeypose>> ArchiveDb::keyposes() const {
  Statement select(db_,
                   "SELECT t.path, k.time_s, k.bar, k.count, k.descriptor FROM keyposes k JOIN takes t ON "
                   "t.id = k.take_id ORDER BY t.path, k.ordinal");
  if (!select.ok()) return sqlite_error("cannot read the keyposes");
  std::vector<StoredKeypose> out;
  while (select.step()) {
    StoredKeypose k;
    k.take = select.text(0);
    k.time_s = sqlite3_column_double(select.get(), 1);
    k.bar = sqlite3_column_int(select.get(), 2);
    k.count = sqlite3_column_int(select.get(), 3);
    const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(select.get(), 4));
    k.descriptor.assign(blob, blob + sqlite3_column_bytes(select.get(), 4));
    out.push_back(std::move(k));
  }
  return out;
}

Result<bool> ArchiveDb::finish() {
  return exec("PRAGMA journal_mode=DELETE");
}

}  // namespace keypose::cli
