// The style spec that `keypose recognize` and `keypose synthesize-task` read (docs/cli.md):
// {"segments": [{"file", "start_frame", "end_frame", "task", "person"}]}, file paths relative to the spec,
// labels strings or integers (null or absent: none). Each motion file is read and prepared onto the body
// model once.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "core/types.h"

namespace keypose::cli {

struct SpecSegment {
  std::string file;  // the motion's path as opened (relative to the spec resolved)
  int start_frame = 0, end_frame = 0;
  std::optional<std::string> task, person;
};

struct PreparedMotion {
  MatrixRX positions;  // #frames by 3·33, metres
  double fps = 0;
};

struct StyleSpec {
  std::vector<SpecSegment> segments;
  std::map<std::string, PreparedMotion> motions;  // by SpecSegment::file
};

// kMalformedFile for JSON that is not a spec (the message names the segment and the key), kInvalidArgument
// for a label that is neither a non-empty string, an integer nor null, kEmptyInput without segments; the
// readers' and prepare_body_motion's errors (naming the file) otherwise.
Result<StyleSpec> read_style_spec(const std::string& spec_path);

}  // namespace keypose::cli
