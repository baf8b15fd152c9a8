// One input of `keypose index build`, from its files to the rows the archive stores: the file's bytes (and an
// AMC's ASF, and its music) hashed to tell whether an earlier run already indexed it with these options;
// else read, mapped (with the --mapping fix for its rig), its music decoded, and core/archive/index_take.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "cli/archive_db.h"
#include "cli/list_archive_inputs.h"
#include "core/archive/index_take.h"
#include "core/types.h"

namespace keypose::cli {

// A mapping fix from a --mapping file: for the rig of this signature (core/body/rig_signature.h), or for
// every take when the file names none.
struct RigMappingFix {
  std::string signature;  // "" for every rig
  MappingOverride fix;
};

struct IndexRunOptions {
  TakeIndexOptions core;
  std::vector<RigMappingFix> mappings;
  std::string options_hash;  // of everything above and the core's version: a take made otherwise is redone
};

struct IndexOutcome {
  enum class Kind { kIndexed, kSkipped, kFailed, kNotATake } kind = Kind::kFailed;
  TakeRow take;    // kIndexed
  ErrorRow error;  // kFailed
};

// kNotATake: a .json or .csv found in a folder whose content is no motion format (ArchiveInput::
// found_in_folder). stored: what the archive holds already (ArchiveDb::stored_states). Never throws and never
// stops a run: every failure (unreadable file or music, a reader's or a stage's error) is an ErrorRow whose
// message names the file.
IndexOutcome index_take_file(const ArchiveInput& input, const IndexRunOptions& options,
                             const std::map<std::string, StoredState>& stored);

}  // namespace keypose::cli
