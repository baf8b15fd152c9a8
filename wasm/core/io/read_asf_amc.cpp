// The ASF/AMC reader composes the pair's parts (core/io/asf_amc_sections.h): the skeleton, the order its
// bones are posed in, the frames, then the joints and their positions.
#include "core/io/read_asf_amc.h"

#include <cmath>
#include <cstdio>

#include "core/io/asf_amc_sections.h"
#include "core/io/text.h"
#include "core/io/units.h"

namespace keypose {

std::string asf_name_for_amc(const std::string& amc_file_name) {
  const std::size_t slash = amc_file_name.find_last_of("/\\");
  const std::size_t start = slash == std::string::npos ? 0 : slash + 1;
  std::string stem = amc_file_name.substr(start);
  const std::size_t dot = stem.find_last_of('.');
  if (dot != std::string::npos) stem = stem.substr(0, dot);
  const std::size_t underscore = stem.find('_');
  if (underscore != std::string::npos && underscore > 0) stem = stem.substr(0, underscore);
  return amc_file_name.substr(0, start) + stem + ".asf";
}

Result<Take> read_asf_amc(ByteView asf_bytes, ByteView amc_bytes, const AsfAmcOptions& options) {
  if (!(options.fps > 0) || !std::isfinite(options.fps))
    return make_error(ErrorCode::kInvalidArgument, "AMC: fps must be positive");
  if (asf_bytes.size == 0) return make_error(ErrorCode::kEmptyInput, "ASF: empty file");
  if (amc_bytes.size == 0) return make_error(ErrorCode::kEmptyInput, "AMC: empty file");
  auto skeleton = asf_amc::read_asf(asf_bytes.text());
  if (!skeleton) return skeleton.error();
  auto order = asf_amc::bone_order(*skeleton);
  if (!order) return order.error();
  auto amc = asf_amc::read_amc_frames(amc_bytes.text(), *skeleton);
  if (!amc) return amc.error();

  Take take;
  take.format = "amc";
  take.fps = options.fps;
  take.subject = skeleton->name;
  take.source_up_axis = 'y';
  char unit_name[32];
  std::snprintf(unit_name, sizeof unit_name, "in/%g", skeleton->length_unit);
  take.source_unit = unit_name;
  if (amc->missing_bones > 0)
    take.warnings.push_back("AMC: " + std::to_string(amc->missing_bones) +
                            " bone lines missing from frames; those bones keep zero angles");
  if (amc->gaps)
    take.warnings.push_back("AMC: frame numbers are not consecutive; frames are taken in file order");
  take.fps_assumed = true;
  take.warnings.push_back("AMC: no frame rate in the file; " + number_text(options.fps) + " fps assumed");

  asf_amc::name_joints(*skeleton, take);
  take.valid = ValidityRX::Ones(amc->frames, static_cast<Eigen::Index>(take.labels.size()));
  const double metres = find_length_unit("in")->metres / skeleton->length_unit;  // lengths are 1/L inch
  asf_amc::place_joints(*skeleton, *order, *amc, metres, take);
  return take;
}

}  // namespace keypose
