// A motion file from disk as a Take; an AMC finds its ASF beside it by the CMU naming (05_02.amc → 05.asf).
#pragma once

#include <optional>
#include <string>

#include "core/result.h"
#include "core/types.h"

namespace keypose::cli {

// asf: an explicit skeleton for an AMC file (overrides the lookup); mapping: a body-mapping fix
// (core/body/read_mapping_json.h) put into take.mapping_override. Errors name the path.
Result<Take> read_take_file(const std::string& path, const std::optional<std::string>& asf = std::nullopt,
                            const std::optional<std::string>& mapping = std::nullopt);

// The ASF the CMU naming gives for an AMC path ("dir/05_02.amc" → "dir/05.asf").
std::string asf_path_for_amc(const std::string& amc_path);

}  // namespace keypose::cli
