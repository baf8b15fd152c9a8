#include "cli/read_take_file.h"

#include <cctype>

#include "cli/cli_io.h"
#include "core/body/read_mapping_json.h"
#include "core/io/read_take.h"

namespace keypose::cli {

std::string asf_path_for_amc(const std::string& amc_path) {
  const auto slash = amc_path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : amc_path.substr(0, slash + 1);
  std::string base = slash == std::string::npos ? amc_path : amc_path.substr(slash + 1);
  const auto cut = base.find_first_of("_.");
  return dir + base.substr(0, cut) + ".asf";
}

Result<Take> read_take_file(const std::string& path, const std::optional<std::string>& asf,
                            const std::optional<std::string>& mapping) {
  auto bytes = read_file_bytes(path);
  if (!bytes) return bytes.error();
  std::vector<std::uint8_t> companion;
  if (detect_motion_format(*bytes, path) == MotionFormat::kAmc) {
    const std::string asf_path = asf.value_or(asf_path_for_amc(path));
    auto asf_bytes = read_file_bytes(asf_path);
    if (!asf_bytes)
      return make_error(ErrorCode::kIoError, path + ": an AMC file needs its ASF skeleton; " +
                                                 asf_bytes.error().message + " (give one with --asf)");
    companion = std::move(*asf_bytes);
  }
  auto take = read_take(*bytes, path, companion);
  if (!take) return make_error(take.error().code, path + ": " + take.error().message);
  if (mapping) {
    auto mapping_bytes = read_file_bytes(*mapping);
    if (!mapping_bytes) return mapping_bytes.error();
    auto fix = read_mapping_json(*mapping_bytes);
    if (!fix) return make_error(fix.error().code, *mapping + ": " + fix.error().message);
    take->mapping_override = std::move(*fix);
  }
  return take;
}

}  // namespace keypose::cli
