#include "core/io/read_bvh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "core/io/rotation_to_z_up.h"
#include "core/io/text.h"
#include "core/io/tokenize_lines.h"
#include "core/io/units.h"

namespace keypose {

namespace {

constexpr std::size_t kMaxValues = std::size_t{1} << 28;  // doubles: refuse takes above 2 GiB
constexpr int kMaxDepth = 512;

enum class Channel { kXpos, kYpos, kZpos, kXrot, kYrot, kZrot };

struct Joint {
  std::string name;
  int parent = -1;
  int line = 0;
  bool end_site = false;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<Channel> channels;
  int first_channel = 0;  // index of this joint's first value in a frame line
};

using Line = TokenLine;

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && to_lower(a) == to_lower(b);
}

bool parse_channel(std::string_view token, Channel& out) {
  static const std::pair<const char*, Channel> kNames[] = {
      {"Xposition", Channel::kXpos}, {"Yposition", Channel::kYpos}, {"Zposition", Channel::kZpos},
      {"Xrotation", Channel::kXrot}, {"Yrotation", Channel::kYrot}, {"Zrotation", Channel::kZrot}};
  for (const auto& [name, channel] : kNames)
    if (iequals(token, name)) {
      out = channel;
      return true;
    }
  return false;
}

std::string line_prefix(int line) {
  return "BVH line " + std::to_string(line) + ": ";
}

std::string joined(const std::vector<std::string_view>& tokens, std::size_t from) {
  std::string out;
  for (std::size_t i = from; i < tokens.size(); ++i) {
    if (!out.empty()) out += ' ';
    out += tokens[i];
  }
  return out;
}

std::string kind(const Joint& j, bool root) {
  return j.end_site ? "End Site" : root ? "ROOT" : "JOINT";
}

// Recursive-descent parse of the HIERARCHY block; `at` indexes lines and moves past the parsed block.
class HierarchyParser {
 public:
  HierarchyParser(const std::vector<Line>& lines, std::vector<Joint>& joints)
      : lines_(lines), joints_(joints) {}

  // Parses "ROOT|JOINT name {...}" or "End Site {...}" starting at lines_[at].
  std::optional<Error> parse_block(std::size_t& at, int parent, int depth) {
    if (depth > kMaxDepth) return malformed(lines_[at].number, "hierarchy nested deeper than 512 levels");
    const Line& head = lines_[at];
    // Some writers open the block on the same line: "JOINT LeftArm {".
    std::vector<std::string_view> words = head.tokens;
    const bool brace_inline = words.size() > 1 && words.back() == "{";
    if (brace_inline) words.pop_back();
    Joint joint;
    joint.parent = parent;
    joint.line = head.number;
    const std::string_view keyword = words[0];
    if (iequals(keyword, "End")) {
      if (parent < 0) return malformed(head.number, "End Site outside a joint");
      joint.end_site = true;
      joint.name = joints_[parent].name + "_end";
    } else {
      if (words.size() < 2) return malformed(head.number, std::string(keyword) + " without a name");
      joint.name = joined(words, 1);
    }
    ++at;
    if (!brace_inline) {
      if (at >= lines_.size() || lines_[at].tokens[0] != "{")
        return malformed(at < lines_.size() ? lines_[at].number : head.number,
                         "expected '{' after " + std::string(keyword) + " '" + joint.name + "'");
      ++at;
    }
    const int index = static_cast<int>(joints_.size());
    joints_.push_back(joint);
    bool have_offset = false;
    while (true) {
      if (at >= lines_.size())
        return malformed(head.number,
                         kind(joint, parent < 0) + " '" + joint.name + "' is not closed (file truncated?)");
      const Line& line = lines_[at];
      const std::string_view word = line.tokens[0];
      if (word == "}") {
        ++at;
        break;
      }
      if (iequals(word, "OFFSET")) {
        if (line.tokens.size() != 4)
          return malformed(line.number, "OFFSET of '" + joint.name + "' needs 3 numbers, has " +
                                            std::to_string(line.tokens.size() - 1));
        for (int k = 0; k < 3; ++k)
          if (!parse_finite_double(line.tokens[k + 1], joints_[index].offset[k]))
            return malformed(line.number, "OFFSET of '" + joint.name + "': '" +
                                              std::string(line.tokens[k + 1]) + "' is not a finite number");
        have_offset = true;
        ++at;
      } else if (iequals(word, "CHANNELS")) {
        if (joint.end_site)
          return malformed(line.number, "End Site of '" + joints_[parent].name + "' has CHANNELS");
        double declared = 0;
        if (line.tokens.size() < 2 || !parse_finite_double(line.tokens[1], declared) || declared < 0 ||
            declared > 6 || declared != std::floor(declared))
          return malformed(line.number, "CHANNELS of '" + joint.name + "' needs a count from 0 to 6");
        if (line.tokens.size() - 2 != static_cast<std::size_t>(declared))
          return malformed(line.number, "CHANNELS of '" + joint.name + "' declares " +
                                            std::to_string(static_cast<int>(declared)) +
                                            " channels but names " + std::to_string(line.tokens.size() - 2));
        std::vector<Channel> channels;
        for (std::size_t k = 2; k < line.tokens.size(); ++k) {
          Channel c;
          if (!parse_channel(line.tokens[k], c))
            return malformed(line.number,
                             "unknown channel '" + std::string(line.tokens[k]) + "' of '" + joint.name + "'");
          if (std::find(channels.begin(), channels.end(), c) != channels.end())
            return malformed(line.number, "channel '" + std::string(line.tokens[k]) + "' repeated in '" +
                                              joint.name + "'");
          channels.push_back(c);
        }
        joints_[index].channels = std::move(channels);
        ++at;
      } else if (iequals(word, "JOINT") || iequals(word, "End")) {
        if (joint.end_site)
          return malformed(line.number, "End Site of '" + joints_[parent].name + "' has children");
        if (iequals(word, "End") &&
            (line.tokens.size() < 2 || !iequals(line.tokens[1], "Site") || line.tokens.size() > 3 ||
             (line.tokens.size() == 3 && line.tokens[2] != "{")))
          return malformed(line.number, "expected 'End Site'");
        if (auto error = parse_block(at, index, depth + 1)) return error;
      } else {
        return malformed(line.number, "unexpected '" + std::string(word) + "' in '" + joint.name + "'");
      }
    }
    if (!have_offset)
      return malformed(head.number, kind(joint, parent < 0) + " '" + joint.name + "' has no OFFSET");
    return std::nullopt;
  }

  static Error malformed(int line, const std::string& what) {
    return make_error(ErrorCode::kMalformedFile, line_prefix(line) + what);
  }

 private:
  const std::vector<Line>& lines_;
  std::vector<Joint>& joints_;
};

Eigen::Matrix3d axis_rotation(Channel c, double degrees) {
  const double r = degrees * (3.14159265358979323846 / 180.0);
  const Eigen::Vector3d axis = c == Channel::kXrot   ? Eigen::Vector3d::UnitX()
                               : c == Channel::kYrot ? Eigen::Vector3d::UnitY()
                                                     : Eigen::Vector3d::UnitZ();
  return Eigen::AngleAxisd(r, axis).toRotationMatrix();
}

// The units a BVH file's length is guessed among (metres per unit from core/io/units).
constexpr const char* kGuessedUnits[] = {"m", "cm", "mm", "in", "in/0.45"};

}  // namespace

bool looks_like_bvh(ByteView bytes) {
  std::string_view text = bytes.text();
  std::size_t i = 0;
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF) i = 3;  // UTF-8 byte-order mark
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  return text.size() - i >= 9 && iequals(text.substr(i, 9), "HIERARCHY");
}

Result<Take> read_bvh(ByteView bytes, const BvhOptions& options) {
  if (options.up_axis != 'y' && options.up_axis != 'z')
    return make_error(ErrorCode::kInvalidArgument, "BVH: up_axis must be 'y' or 'z'");
  double unit_metres = 0;
  std::string unit_name = options.unit;
  if (options.unit != "auto") {
    if (const auto u = find_length_unit(options.unit)) unit_metres = u->metres, unit_name = u->name;
    if (unit_metres == 0)
      return make_error(ErrorCode::kInvalidArgument,
                        "BVH: unknown unit '" + options.unit + "' (m, cm, mm, in, in/0.45)");
  }
  if (bytes.size == 0) return make_error(ErrorCode::kEmptyInput, "BVH: empty file");
  std::string_view text = bytes.text();
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const std::vector<Line> lines = tokenize_lines(text);
  if (lines.empty()) return make_error(ErrorCode::kEmptyInput, "BVH: the file holds only white space");
  if (!iequals(lines[0].tokens[0], "HIERARCHY"))
    return make_error(ErrorCode::kUnsupportedFormat, line_prefix(lines[0].number) +
                                                         "not a BVH file (expected HIERARCHY, found '" +
                                                         std::string(lines[0].tokens[0]) + "')");

  // HIERARCHY
  std::vector<Joint> joints;
  HierarchyParser parser(lines, joints);
  std::size_t at = 1;
  while (at < lines.size() && iequals(lines[at].tokens[0], "ROOT")) {
    if (auto error = parser.parse_block(at, -1, 0)) return *error;
  }
  if (joints.empty())
    return HierarchyParser::malformed(at < lines.size() ? lines[at].number : lines.back().number,
                                      "expected ROOT");
  if (at >= lines.size() || !iequals(lines[at].tokens[0], "MOTION"))
    return HierarchyParser::malformed(
        at < lines.size() ? lines[at].number : lines.back().number,
        at < lines.size() ? "expected MOTION or ROOT, found '" + std::string(lines[at].tokens[0]) + "'"
                          : "no MOTION section (file truncated?)");
  int channel_count = 0;
  for (auto& j : joints) {
    j.first_channel = channel_count;
    channel_count += static_cast<int>(j.channels.size());
  }

  // MOTION header
  ++at;
  auto header_value = [&](const char* key, int words, double& value) -> std::optional<Error> {
    if (at >= lines.size())
      return HierarchyParser::malformed(lines.back().number,
                                        std::string("missing '") + key + "' (file truncated?)");
    const Line& line = lines[at];
    // "Frames: 195" or "Frame Time: 0.033": the key's words, then one number.
    std::string key_text = joined(
        std::vector<std::string_view>(line.tokens.begin(),
                                      line.tokens.begin() + std::min<std::size_t>(words, line.tokens.size())),
        0);
    if (!iequals(key_text, key) || line.tokens.size() != static_cast<std::size_t>(words) + 1 ||
        !parse_finite_double(line.tokens[words], value))
      return HierarchyParser::malformed(line.number, std::string("expected '") + key + " <number>'");
    ++at;
    return std::nullopt;
  };
  double declared_frames = 0, frame_time = 0;
  if (auto e = header_value("Frames:", 1, declared_frames)) return *e;
  if (declared_frames < 0 || declared_frames != std::floor(declared_frames))
    return HierarchyParser::malformed(
        lines[at - 1].number, "Frames must be a whole number, not " + std::string(lines[at - 1].tokens[1]));
  if (auto e = header_value("Frame Time:", 2, frame_time)) return *e;
  if (frame_time <= 0)
    return HierarchyParser::malformed(
        lines[at - 1].number, "Frame Time must be positive, not " + std::string(lines[at - 1].tokens[2]));
  const std::size_t frames_available = lines.size() - at;
  const auto frame_count = static_cast<std::size_t>(declared_frames);
  if (frame_count == 0)
    return make_error(ErrorCode::kEmptyInput,
                      line_prefix(lines[at - 2].number) + "the file declares 0 frames");
  if (frames_available < frame_count)
    return HierarchyParser::malformed(
        lines.back().number, "'Frames: " + std::to_string(frame_count) + "' but only " +
                                 std::to_string(frames_available) + " frame lines follow (file truncated?)");
  const std::size_t columns = 3 * joints.size();
  if (frame_count * std::max<std::size_t>(columns, static_cast<std::size_t>(channel_count)) > kMaxValues)
    return make_error(ErrorCode::kTooLarge, "BVH: " + std::to_string(frame_count) + " frames of " +
                                                std::to_string(joints.size()) + " joints is too large");

  Take take;
  take.format = "bvh";
  take.fps = 1.0 / frame_time;
  take.source_up_axis = options.up_axis;
  for (const auto& j : joints) take.labels.push_back(j.name), take.parents.push_back(j.parent);
  take.positions.resize(static_cast<Eigen::Index>(frame_count), static_cast<Eigen::Index>(columns));
  take.valid =
      ValidityRX::Ones(static_cast<Eigen::Index>(frame_count), static_cast<Eigen::Index>(joints.size()));
  if (frames_available > frame_count)
    take.warnings.push_back("BVH: " + std::to_string(frames_available - frame_count) + " lines after the " +
                            std::to_string(frame_count) + " declared frames were ignored");

  std::vector<double> values(static_cast<std::size_t>(channel_count));
  std::vector<Eigen::Matrix3d> world_rotation(joints.size());
  std::vector<Eigen::Vector3d> world_position(joints.size());
  for (std::size_t f = 0; f < frame_count; ++f) {
    const Line& line = lines[at + f];
    if (line.tokens.size() != static_cast<std::size_t>(channel_count)) {
      std::string detail;
      if (line.tokens.size() < static_cast<std::size_t>(channel_count)) {
        // Name the joint whose channels the line runs out in.
        for (std::size_t j = 0; j < joints.size(); ++j) {
          const auto& joint = joints[j];
          const std::size_t end = joint.first_channel + joint.channels.size();
          if (end > line.tokens.size()) {
            const std::size_t have = line.tokens.size() > static_cast<std::size_t>(joint.first_channel)
                                         ? line.tokens.size() - joint.first_channel
                                         : 0;
            detail = ": " + kind(joint, joint.parent < 0) + " '" + joint.name + "' declares " +
                     std::to_string(joint.channels.size()) + " channels, frame " + std::to_string(f + 1) +
                     " has " + std::to_string(have) + " values for it";
            break;
          }
        }
      }
      return HierarchyParser::malformed(
          line.number, "frame " + std::to_string(f + 1) + " has " + std::to_string(line.tokens.size()) +
                           " values, the hierarchy declares " + std::to_string(channel_count) + " channels" +
                           detail);
    }
    for (std::size_t k = 0; k < values.size(); ++k)
      if (!parse_finite_double(line.tokens[k], values[k]))
        return HierarchyParser::malformed(
            line.number, "value " + std::to_string(k + 1) + " of frame " + std::to_string(f + 1) +
                             " is not a finite number ('" + std::string(line.tokens[k]) + "')");
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const Joint& joint = joints[j];
      Eigen::Vector3d translation = joint.offset;
      Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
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

  // Unit: guessed from the median vertical extent (file units) unless given.
  const int up = options.up_axis == 'y' ? 1 : 2;
  std::vector<double> extents(frame_count);
  for (std::size_t f = 0; f < frame_count; ++f) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const double v = take.positions(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(3 * j + up));
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    extents[f] = hi - lo;
  }
  std::nth_element(extents.begin(), extents.begin() + extents.size() / 2, extents.end());
  const double height = extents[extents.size() / 2];
  if (unit_metres == 0) {
    if (!(height > 0)) {
      unit_metres = 0.01;
      unit_name = "cm";
      take.warnings.push_back("BVH: the skeleton has no height; length unit assumed to be cm");
    } else {
      double best = INFINITY;
      for (const char* name : kGuessedUnits) {
        const double metres = find_length_unit(name)->metres;
        const double miss = std::abs(std::log(height * metres / 1.45));
        if (miss < best) {
          best = miss;
          unit_metres = metres;
          unit_name = name;
        }
      }
      char buffer[160];
      std::snprintf(
          buffer, sizeof buffer,
          "BVH: length unit guessed as %s from the skeleton's median height of %.4g file units (%.2f m)",
          unit_name.c_str(), height, height * unit_metres);
      take.warnings.push_back(buffer);
    }
  }
  take.source_unit = unit_name;

  // To metres, Z up: (x, y, z) → (x, −z, y) for Y-up files.
  const Eigen::Matrix3d to_z_up = rotation_to_z_up(options.up_axis);
  for (Eigen::Index f = 0; f < take.positions.rows(); ++f)
    for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(joints.size()); ++j) {
      auto p = take.positions.block<1, 3>(f, 3 * j);
      p = (to_z_up * p.transpose().cast<double>() * unit_metres).transpose().cast<float>();
    }
  return take;
}

}  // namespace keypose
