// keypose index search ARCHIVE.sqlite (--take PATH --time S | --pose FILE) [-k 10] [--mirror]
// [--exclude-take]
//                      [--body whole|upper|lower] [--descriptor positions|relational]
// The k keyposes of an archive nearest to a query pose, through the same core search as the page
// (core/archive/search_poses.h). Prints {"results": [{"take", "time", "bar", "count", "distance",
// "mirrored"}], "query": {...}, "keyposes", "descriptor", "body", "mirror"}.
#pragma once

#include "cli/commands.h"

namespace keypose::cli {

extern const char* const kIndexSearchUsage;
int run_index_search(const Args& args);

}  // namespace keypose::cli
