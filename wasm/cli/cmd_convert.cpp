// keypose convert IN OUT.trc|OUT.csv [--sigma S] [--asf SKELETON]: any motion file, mapped onto the 33-marker
// body model (gaps filled, smoothed), written as TRC or as the plain marker CSV (docs/cli.md).
#include <cctype>
#include <cmath>
#include <iostream>
#include <string>

#include "cli/cli_io.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/read_take_file.h"
#include "core/body/body_model.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/text.h"
#include "core/io/write_csv.h"
#include "core/io/write_trc.h"

namespace keypose::cli {
namespace {

constexpr const char* kUsage =
    "convert IN OUT.trc|OUT.csv [--sigma S] [--asf SKELETON.asf] [--mapping FILE]   body-model markers as "
    "TRC or CSV";

std::string lower_extension(const std::string& path) {
  const auto slash = path.find_last_of("/\\");
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return to_lower(std::string_view(path).substr(dot + 1));
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The body motion as a Take of the body model's markers, for write_trc.
Take body_take(const BodyMotion& motion, const std::string& subject) {
  Take take;
  take.positions = motion.positions;
  take.valid = ValidityRX::Ones(motion.positions.rows(), kBodyMarkerCount);
  take.fps = motion.fps;
  for (const BodyMarker& m : body_model().markers) take.labels.push_back(m.name);
  take.subject = subject;
  return take;
}

int run_convert(const Args& args) {
  PrepareOptions prepare;
  std::optional<std::string> asf, mapping;
  std::vector<std::string> files;
  Options options("convert", kUsage);
  options.number("--sigma", prepare.smooth_sigma_s, "Gaussian low-pass sigma in seconds (0: none)", {0})
      .text("--asf", asf, "the ASF skeleton of an AMC take (else found beside it)")
      .text("--mapping", mapping, "a body-part mapping JSON exported by the app (fixes a rig's mapping)")
      .positionals(files, 2, 2);
  if (auto exit = options.parse(args)) return *exit;
  const std::string& in = files[0];
  const std::string& out = files[1];
  const std::string ext = lower_extension(out);
  if (ext != "trc" && ext != "csv")
    return options.fail(out + ": the output's extension says the format: .trc or .csv");

  auto take = read_take_file(in, asf, mapping);
  if (!take) return print_error(take.error());
  auto body = prepare_body_motion(*take, prepare);
  if (!body) return print_error(make_error(body.error().code, in + ": " + body.error().message));

  std::string text;
  if (ext == "trc") {
    TrcWriteOptions o;
    o.file_name = base_name(out);
    text = write_trc(body_take(*body, take->subject), o);
  } else {
    text = write_csv(*body);
  }
  if (auto written = write_file_text(out, text); !written) return print_error(written.error());

  const nlohmann::json summary = {{"frames", body->positions.rows()},
                                  {"fps", body->fps},
                                  {"found", static_cast<int>(body->found.cast<int>().sum())},
                                  {"synthesized", static_cast<int>(body->synthesized.cast<int>().sum())},
                                  {"filled_share", body->filled_share},
                                  {"out", out}};
  std::cout << summary.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
  return 0;
}

const CommandRegistration kRegistration{"convert", kUsage, run_convert};

}  // namespace
}  // namespace keypose::cli
