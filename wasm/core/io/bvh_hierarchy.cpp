// The HIERARCHY of a BVH file: a recursive-descent parse of its ROOT, JOINT and End Site blocks.
#include <algorithm>
#include <cmath>

#include "core/io/bvh_sections.h"
#include "core/io/text.h"

namespace keypose::bvh {

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && to_lower(a) == to_lower(b);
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

std::string kind(const Joint& j) {
  return j.end_site ? "End Site" : j.parent < 0 ? "ROOT" : "JOINT";
}

namespace {

constexpr int kMaxDepth = 512;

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

// `at` indexes lines and moves past each parsed block.
class HierarchyParser {
 public:
  HierarchyParser(const std::vector<TokenLine>& lines, std::vector<Joint>& joints)
      : lines_(lines), joints_(joints) {}

  // Parses "ROOT|JOINT name {...}" or "End Site {...}" starting at lines_[at].
  std::optional<Error> parse_block(std::size_t& at, int parent, int depth);

 private:
  std::optional<Error> open_block(std::size_t& at, int parent, Joint& joint);
  std::optional<Error> offset(const TokenLine& line, Joint& joint);
  std::optional<Error> channels(const TokenLine& line, Joint& joint);

  const std::vector<TokenLine>& lines_;
  std::vector<Joint>& joints_;
};

// The block's head line (its keyword and name) and its opening brace, on the same line or the next.
std::optional<Error> HierarchyParser::open_block(std::size_t& at, int parent, Joint& joint) {
  const TokenLine& head = lines_[at];
  // Some writers open the block on the same line: "JOINT LeftArm {".
  std::vector<std::string_view> words = head.tokens;
  const bool brace_inline = words.size() > 1 && words.back() == "{";
  if (brace_inline) words.pop_back();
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
  return std::nullopt;
}

std::optional<Error> HierarchyParser::offset(const TokenLine& line, Joint& joint) {
  if (line.tokens.size() != 4)
    return malformed(line.number, "OFFSET of '" + joint.name + "' needs 3 numbers, has " +
                                      std::to_string(line.tokens.size() - 1));
  for (int k = 0; k < 3; ++k)
    if (!parse_finite_double(line.tokens[k + 1], joint.offset[k]))
      return malformed(line.number, "OFFSET of '" + joint.name + "': '" + std::string(line.tokens[k + 1]) +
                                        "' is not a finite number");
  return std::nullopt;
}

std::optional<Error> HierarchyParser::channels(const TokenLine& line, Joint& joint) {
  if (joint.end_site)
    return malformed(line.number, "End Site of '" + joints_[joint.parent].name + "' has CHANNELS");
  double declared = 0;
  if (line.tokens.size() < 2 || !parse_finite_double(line.tokens[1], declared) || declared < 0 ||
      declared > 6 || declared != std::floor(declared))
    return malformed(line.number, "CHANNELS of '" + joint.name + "' needs a count from 0 to 6");
  if (line.tokens.size() - 2 != static_cast<std::size_t>(declared))
    return malformed(line.number, "CHANNELS of '" + joint.name + "' declares " +
                                      std::to_string(static_cast<int>(declared)) + " channels but names " +
                                      std::to_string(line.tokens.size() - 2));
  std::vector<Channel> channels;
  for (std::size_t k = 2; k < line.tokens.size(); ++k) {
    Channel c;
    if (!parse_channel(line.tokens[k], c))
      return malformed(line.number,
                       "unknown channel '" + std::string(line.tokens[k]) + "' of '" + joint.name + "'");
    if (std::find(channels.begin(), channels.end(), c) != channels.end())
      return malformed(line.number,
                       "channel '" + std::string(line.tokens[k]) + "' repeated in '" + joint.name + "'");
    channels.push_back(c);
  }
  joint.channels = std::move(channels);
  return std::nullopt;
}

std::optional<Error> HierarchyParser::parse_block(std::size_t& at, int parent, int depth) {
  if (depth > kMaxDepth) return malformed(lines_[at].number, "hierarchy nested deeper than 512 levels");
  const int head_line = lines_[at].number;
  Joint joint;
  if (auto error = open_block(at, parent, joint)) return error;
  const int index = static_cast<int>(joints_.size());
  joints_.push_back(joint);
  bool have_offset = false;
  while (true) {
    if (at >= lines_.size())
      return malformed(head_line, kind(joint) + " '" + joint.name + "' is not closed (file truncated?)");
    const TokenLine& line = lines_[at];
    const std::string_view word = line.tokens[0];
    if (word == "}") {
      ++at;
      break;
    }
    if (iequals(word, "OFFSET")) {
      if (auto error = offset(line, joints_[index])) return error;
      have_offset = true;
      ++at;
    } else if (iequals(word, "CHANNELS")) {
      if (auto error = channels(line, joints_[index])) return error;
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
  if (!have_offset) return malformed(head_line, kind(joint) + " '" + joint.name + "' has no OFFSET");
  return std::nullopt;
}

}  // namespace

Result<std::vector<Joint>> read_hierarchy(const std::vector<TokenLine>& lines, std::size_t& at) {
  std::vector<Joint> joints;
  HierarchyParser parser(lines, joints);
  while (at < lines.size() && iequals(lines[at].tokens[0], "ROOT")) {
    if (auto error = parser.parse_block(at, -1, 0)) return *error;
  }
  if (joints.empty())
    return malformed(at < lines.size() ? lines[at].number : lines.back().number, "expected ROOT");
  if (at >= lines.size() || !iequals(lines[at].tokens[0], "MOTION"))
    return malformed(at < lines.size() ? lines[at].number : lines.back().number,
                     at < lines.size()
                         ? "expected MOTION or ROOT, found '" + std::string(lines[at].tokens[0]) + "'"
                         : "no MOTION section (file truncated?)");
  int channel_count = 0;
  for (auto& j : joints) {
    j.first_channel = channel_count;
    channel_count += static_cast<int>(j.channels.size());
  }
  return joints;
}

}  // namespace keypose::bvh
