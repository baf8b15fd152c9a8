#include "cli/merge_archives.h"

#include <map>
#include <utility>

namespace keypose::cli {
namespace {

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

Result<MergeCounts> merge_archives(const std::vector<std::string>& shards, ArchiveDb& out) {
  MergeCounts counts;
  std::map<std::string, std::string> meta;
  std::string first_shard;
  for (const std::string& shard : shards) {
    std::map<std::string, std::string> shard_meta;
    {
      auto db = ArchiveDb::open_to_read(shard);  // checks the schema version
      if (!db) return db.error();
      auto m = db->meta();
      if (!m) return m.error();
      shard_meta = std::move(*m);
    }
    if (!shard_meta.count("options_hash"))
      return make_error(ErrorCode::kInvalidArgument,
                        shard + ": not an archive made by `keypose index build`");
    if (meta.empty()) {
      meta = shard_meta;
      first_shard = shard;
    } else if (shard_meta["options_hash"] != meta["options_hash"] ||
               shard_meta["core_version"] != meta["core_version"]) {
      return make_error(ErrorCode::kInvalidArgument, shard +
                                                         ": made with other options or another core than " +
                                                         first_shard + " (meta options_hash, core_version)");
    }
    const std::string sql =
        "ATTACH DATABASE " + quoted(shard) +
        " AS shard;"
        "BEGIN;"
        "DELETE FROM errors WHERE path IN (SELECT path FROM shard.takes UNION SELECT path FROM shard.errors);"
        "DELETE FROM takes WHERE path IN (SELECT path FROM shard.takes UNION SELECT path FROM shard.errors);"
        "INSERT INTO takes SELECT * FROM shard.takes ORDER BY path;"
        "INSERT INTO keyposes SELECT * FROM shard.keyposes ORDER BY take_id, ordinal;"
        "INSERT INTO errors SELECT * FROM shard.errors ORDER BY path;"
        "COMMIT;";
    if (auto ok = out.exec(sql); !ok) {
      static_cast<void>(out.exec("ROLLBACK"));
      static_cast<void>(out.exec("DETACH DATABASE shard"));
      return make_error(ok.error().code, "merging " + shard + ": " + ok.error().message);
    }
    if (auto ok = out.exec("DETACH DATABASE shard"); !ok) return ok.error();
    ++counts.shards;
  }
  if (!meta.empty())
    if (auto ok = out.set_meta(meta); !ok) return ok.error();
  for (auto [table, target] : {std::pair{"takes", &counts.takes}, std::pair{"keyposes", &counts.keyposes},
                               std::pair{"errors", &counts.errors}}) {
    auto rows = out.row_count(table);
    if (!rows) return rows.error();
    *target = *rows;
  }
  return counts;
}

}  // namespace keypose::cli
