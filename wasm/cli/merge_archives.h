// `keypose index merge`: shards made by `index build --shard I/N` (on one machine or many) into one archive.
// Take ids are hashes of the paths (take_id_for_path), so the rows are the same whatever the number of
// shards or jobs that made them; a path in several shards keeps the last shard's rows.
#pragma once

#include <string>
#include <vector>

#include "cli/archive_db.h"
#include "core/result.h"

namespace keypose::cli {

struct MergeCounts {
  int shards = 0;
  long long takes = 0;
  long long keyposes = 0;
  long long errors = 0;
};

// out: created or added to. The shards must be archives of this schema made with the same options
// (meta.options_hash), else kInvalidArgument naming the one that differs; out's meta becomes theirs. Each
// shard is copied in one transaction, takes in path order.
Result<MergeCounts> merge_archives(const std::vector<std::string>& shards, ArchiveDb& out);

}  // namespace keypose::cli
