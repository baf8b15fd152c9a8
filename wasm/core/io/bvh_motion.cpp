// The MOTION section of a BVH file: its header ("Frames:", "Frame Time:") and the frame lines, each posed
// into world joint positions by the joints' channels.
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/io/bvh_sections.h"

namespace keypose::bvh {

namespace {

// "Frames: 195" or "Frame Time: 0.033" at lines[at]: the key's words, then one number.
std::optional<Error> header_value(const std::vector<TokenLine>& lines, std::size_t at, const char* key,
                                  int words, double& value) {
  if (at >= lines.size())
    return malformed(lines.back().number, std::string("missing '") + key + "' (file truncated?)");
  const TokenLine& line = lines[at];
  std::string key_text =
      joined(std::vector<std::string_view>(
                 line.tokens.begin(), line.tokens.begin() + std::min<std::size_t>(words, line.tokens.size())),
             0);
  if (!iequals(key_text, key) || line.tokens.size() != static_cast<std::size_t>(words) + 1 ||
      !parse_finite_double(line.tokens[words], value))
    return malformed(line.number, std::string("expected '") + key + " <number>'");
  return std::nullopt;
}

Eigen::Matrix3d axis_rotation(Channel c, double degrees) {
  const double r = degrees * (3.14159265358979323846 / 180.0);
  const Eigen::Vector3d axis = c == Channel::kXrot   ? Eigen::Vector3d::UnitX()
                               : c == Channel::kYrot ? Eigen::Vector3d::UnitY()
                                                     : Eigen::Vector3d::UnitZ();
  return Eigen::AngleAxisd(r, axis).toRotationMatrix();
}

// A frame line with the wrong number of values: which joint's channels it runs out in, when it is short.
Error value_count_error(const TokenLine& line, std::size_t frame, const std::vector<Joint>& joints,
                        int channel_count) {
  std::string detail;
  if (line.tokens.size() < static_cast<std::size_t>(channel_count)) {
    for (const Joint& joint : joints) {
      const std::size_t end = joint.first_channel + joint.channels.size();
      if (end > line.tokens.size()) {
        const std::size_t have = line.tokens.size() > static_cast<std::size_t>(joint.first_channel)
                                     ? line.tokens.size() - joint.first_channel
                                     : 0;
        detail = ": " + kind(joint) + " '" + joint.name + "' declares " +
                 std::to_string(joint.channels.size()) + " channels, frame " + std::to_string(frame + 1) +
                 " has " + std::to_string(have) + " values for it";
        break;
      }
    }
  }
  return malformed(line.number, "frame " + std::to_string(frame + 1) + " has " +
                                    std::to_string(line.tokens.size()) + " values, the hierarchy declares " +
                                    std::to_string(channel_count) + " channels" + detail);
}

// One joint's local transform from its channel values: position channels replace the OFFSET's components,
// rotation channels multiply in the order listed (the first outermost).
void local_transform(const Joint& joint, const std::vector<double>& values, Eigen::Vector3d& translation,
                     Eigen::Matrix3d& rotation) {
  translation = joint.offset;
  rotation = Eigen::Matrix3d::Identity();
  for (std::size_t c = 0; c < joint.channels.size(); ++c) {
    const double v = values[joint.first_channel + c];
    switch (joint.channels[c]) {
      case Channel::kXpos:
        translation.x() = v;
        break;
      case Channel::kYpos:
        translation.y() = v;
        break;
      case Channel::kZpos:
        translation.z() = v;
        break;
      default:
        rotation = rotation * axis_rotation(joint.channels[c], v);
        break;
    }
  }
}

}  // namespace

Result<MotionHeader> read_motion_header(const std::vector<TokenLine>& lines, std::size_t at,
                                        const std::vector<Joint>& joints, int channel_count) {
  double declared_frames = 0, frame_time = 0;
  if (auto e = header_value(lines, at, "Frames:", 1, declared_frames)) return *e;
  ++at;
  if (declared_frames < 0 || declared_frames != std::floor(declared_frames))
    return malformed(lines[at - 1].number,
                     "Frames must be a whole number, not " + std::string(lines[at - 1].tokens[1]));
  if (auto e = header_value(lines, at, "Frame Time:", 2, frame_time)) return *e;
  ++at;
  if (frame_time <= 0)
    return malformed(lines[at - 1].number,
                     "Frame Time must be positive, not " + std::string(lines[at - 1].tokens[2]));
  const std::size_t frames_available = lines.size() - at;
  const auto frame_count = static_cast<std::size_t>(declared_frames);
  if (frame_count == 0)
    return make_error(ErrorCode::kEmptyInput,
                      line_prefix(lines[at - 2].number) + "the file declares 0 frames");
  if (frames_available < frame_count)
    return malformed(lines.back().number, "'Frames: " + std::to_string(frame_count) + "' but only " +
                                              std::to_string(frames_available) +
                                              " frame lines follow (file truncated?)");
  const std::size_t columns = 3 * joints.size();
  if (frame_count * std::max<std::size_t>(columns, static_cast<std::size_t>(channel_count)) > kMaxValues)
    return make_error(ErrorCode::kTooLarge, "BVH: " + std::to_string(frame_count) + " frames of " +
                                                std::to_string(joints.size()) + " joints is too large");
  return MotionHeader{frame_count, frame_time, at, frames_available - frame_count};
}

std::optional<Error> read_frames(const std::vector<TokenLine>& lines, const MotionHeader& header,
                                 const std::vector<Joint>& joints, int channel_count, Take& take) {
  std::vector<double> values(static_cast<std::size_t>(channel_count));
  std::vector<Eigen::Matrix3d> world_rotation(joints.size());
  std::vector<Eigen::Vector3d> world_position(joints.size());
  for (std::size_t f = 0; f < header.frame_count; ++f) {
    const TokenLine& line = lines[header.first_line + f];
    if (line.tokens.size() != static_cast<std::size_t>(channel_count))
      return value_count_error(line, f, joints, channel_count);
    for (std::size_t k = 0; k < values.size(); ++k)
      if (!parse_finite_double(line.tokens[k], values[k]))
        return malformed(line.number, "value " + std::to_string(k + 1) + " of frame " +
                                          std::to_string(f + 1) + " is not a finite number ('" +
                                          std::string(line.tokens[k]) + "')");
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const Joint& joint = joints[j];
      Eigen::Vector3d translation;
      Eigen::Matrix3d rotation;
      local_transform(joint, values, translation, rotation);
      if (joint.parent < 0) {
        world_rotation[j] = rotation;
        world_position[j] = translation;
      } else {
        world_rotation[j] = world_rotation[joint.parent] * rotation;
        world_position[j] = world_position[joint.parent] + world_rotation[joint.parent] * translation;
      }
      take.positions.block<1, 3>(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(3 * j)) =
          world_position[j].transpose().cast<float>();
    }
  }
  return std::nullopt;
}

}  // namespace keypose::bvh
