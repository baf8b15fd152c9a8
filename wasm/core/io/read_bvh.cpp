// The BVH reader composes the file's parts (core/io/bvh_sections.h) in the order the file gives them: the
// HIERARCHY, the MOTION header, the frames; then the unit and the turn to metres, Z up.
#include "core/io/read_bvh.h"

#include <cctype>

#include "core/io/bvh_sections.h"
#include "core/io/rotation_to_z_up.h"
#include "core/io/tokenize_lines.h"
#include "core/io/units.h"

namespace keypose {

bool looks_like_bvh(ByteView bytes) {
  std::string_view text = bytes.text();
  std::size_t i = 0;
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF) i = 3;  // UTF-8 byte-order mark
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  return text.size() - i >= 9 && bvh::iequals(text.substr(i, 9), "HIERARCHY");
}

Result<Take> read_bvh(ByteView bytes, const BvhOptions& options) {
  if (options.up_axis != 'y' && options.up_axis != 'z')
    return make_error(ErrorCode::kInvalidArgument, "BVH: up_axis must be 'y' or 'z'");
  bvh::LengthUnitChoice unit{0, options.unit};
  if (options.unit != "auto") {
    if (const auto u = find_length_unit(options.unit)) unit = {u->metres, std::string(u->name)};
    if (unit.metres == 0)
      return make_error(ErrorCode::kInvalidArgument,
                        "BVH: unknown unit '" + options.unit + "' (m, cm, mm, in, in/0.45)");
  }
  if (bytes.size == 0) return make_error(ErrorCode::kEmptyInput, "BVH: empty file");
  std::string_view text = bytes.text();
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const std::vector<TokenLine> lines = tokenize_lines(text);
  if (lines.empty()) return make_error(ErrorCode::kEmptyInput, "BVH: the file holds only white space");
  if (!bvh::iequals(lines[0].tokens[0], "HIERARCHY"))
    return make_error(ErrorCode::kUnsupportedFormat, bvh::line_prefix(lines[0].number) +
                                                         "not a BVH file (expected HIERARCHY, found '" +
                                                         std::string(lines[0].tokens[0]) + "')");

  std::size_t at = 1;
  auto joints = bvh::read_hierarchy(lines, at);
  if (!joints) return joints.error();
  const int channel_count =
      joints->empty() ? 0 : joints->back().first_channel + static_cast<int>(joints->back().channels.size());
  auto header = bvh::read_motion_header(lines, at + 1, *joints, channel_count);
  if (!header) return header.error();

  Take take;
  take.format = "bvh";
  take.fps = 1.0 / header->frame_time;
  take.source_up_axis = options.up_axis;
  for (const auto& j : *joints) take.labels.push_back(j.name), take.parents.push_back(j.parent);
  const auto frames = static_cast<Eigen::Index>(header->frame_count);
  take.positions.resize(frames, static_cast<Eigen::Index>(3 * joints->size()));
  take.valid = ValidityRX::Ones(frames, static_cast<Eigen::Index>(joints->size()));
  if (header->lines_after > 0)
    take.warnings.push_back("BVH: " + std::to_string(header->lines_after) + " lines after the " +
                            std::to_string(header->frame_count) + " declared frames were ignored");
  if (auto error = bvh::read_frames(lines, *header, *joints, channel_count, take)) return *error;

  // Unit: guessed from the median vertical extent (file units) unless given.
  if (unit.metres == 0)
    unit = bvh::guess_length_unit(bvh::median_height(take, options.up_axis == 'y' ? 1 : 2), take.warnings);
  take.source_unit = unit.name;

  // To metres, Z up: (x, y, z) → (x, −z, y) for Y-up files.
  const Eigen::Matrix3d to_z_up = rotation_to_z_up(options.up_axis);
  for (Eigen::Index f = 0; f < take.positions.rows(); ++f)
    for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(joints->size()); ++j) {
      auto p = take.positions.block<1, 3>(f, 3 * j);
      p = (to_z_up * p.transpose().cast<double>() * unit.metres).transpose().cast<float>();
    }
  return take;
}

}  // namespace keypose
