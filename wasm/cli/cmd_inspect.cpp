// keypose inspect FILE [--asf SKELETON]: what a mocap file holds and how much of the body model it covers.
#include <algorithm>
#include <cmath>

#include "cli/cli_io.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/read_take_file.h"
#include "core/body/prepare_body_motion.h"

namespace keypose::cli {
namespace {

constexpr const char* kUsage =
    "inspect FILE [--asf SKELETON.asf] [--mapping FILE]   what a mocap file holds (JSON)";

int run_inspect(const Args& args) {
  std::optional<std::string> asf, mapping;
  std::vector<std::string> files;
  Options options("inspect", kUsage);
  options.text("--asf", asf, "the ASF skeleton of an AMC take (else found beside it)")
      .text("--mapping", mapping, "a body-part mapping JSON exported by the app (fixes a rig's mapping)")
      .positionals(files, 1, 1);
  if (auto exit = options.parse(args)) return *exit;
  auto take = read_take_file(files[0], asf, mapping);
  if (!take) return print_error(take.error());
  std::vector<std::string> warnings = take->warnings;
  int found = 0;
  BodyMapping mapped;
  if (auto body = prepare_body_motion(*take)) {
    found = static_cast<int>(body->found.sum());
    mapped = body->mapping;
    for (const auto& w : body->warnings)
      if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
  } else {
    warnings.push_back("not mapped onto the body model: " + body.error().message);
  }
  return print_json({{"format", take->format},
                     {"frames", take->frame_count()},
                     {"fps", take->fps},
                     {"duration_s", take->duration_s()},
                     {"labels", take->labels},
                     {"subject", take->subject},
                     {"unit", take->source_unit},
                     {"up_axis", std::string(1, take->source_up_axis)},
                     {"body_markers_found", found},
                     {"rig", mapped.rig},
                     {"height_m", std::round(mapped.height_m * 100) / 100},
                     {"missing_markers", mapped.missing},
                     {"analyses_unavailable", mapped.analyses_unavailable},
                     {"warnings", warnings}});
}

const CommandRegistration kRegistration{"inspect", kUsage, run_inspect};

}  // namespace
}  // namespace keypose::cli
