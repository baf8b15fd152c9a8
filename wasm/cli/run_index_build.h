// The parallel part of `keypose index build`: `jobs` worker threads analyse the inputs (index_take_file), the
// calling thread alone writes, each take in its own transaction as soon as it is done, so a crash or Ctrl-C
// loses at most the takes in flight.
#pragma once

#include <atomic>
#include <vector>

#include "cli/archive_db.h"
#include "cli/index_take_file.h"
#include "cli/list_archive_inputs.h"
#include "core/result.h"

namespace keypose::cli {

struct BuildCounts {
  int indexed = 0;
  int skipped = 0;         // already in the archive with the same content and options
  int failed = 0;          // a row in errors
  int not_takes = 0;       // files a folder scan passed over (not a motion format by their content)
  long long keyposes = 0;  // written by this run
  bool interrupted = false;
};

// stop: set (by a signal handler) to finish the takes in flight and write no more. Fails only when the
// archive cannot be written (a full disk, say); a take's failure is a row in errors.
Result<BuildCounts> run_index_build(ArchiveDb& db, const std::vector<ArchiveInput>& inputs,
                                    const IndexRunOptions& options, int jobs, const std::atomic<bool>& stop);

}  // namespace keypose::cli
