// The parts of a BVH file (see read_bvh.h for the format and the kinematics), read one by one as read_c3d
// reads its sections: the HIERARCHY (joints with their offsets and channels), the MOTION header (frame count
// and time), the frame lines (posed into world positions), and the length unit guessed from the skeleton's
// height. read_bvh.cpp composes them. Every message starts "BVH line N: " (or "BVH: ") and says what is
// wrong.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/io/tokenize_lines.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose::bvh {

constexpr std::size_t kMaxValues = std::size_t{1} << 28;  // doubles: refuse takes above 2 GiB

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

bool iequals(std::string_view a, std::string_view b);  // case-insensitive
std::string line_prefix(int line);                     // "BVH line N: "
inline Error malformed(int line, const std::string& what) {
  return make_error(ErrorCode::kMalformedFile, line_prefix(line) + what);
}
std::string kind(const Joint& joint);  // "ROOT", "JOINT" or "End Site", for messages
// The tokens from `from` on, joined by single spaces.
std::string joined(const std::vector<std::string_view>& tokens, std::size_t from);

// The joints of the HIERARCHY (its ROOT blocks from lines[at], `at` left at the MOTION line), in file order,
// each with its first channel's index in a frame line. Errors: kMalformedFile naming the line (a block not
// closed, a bad OFFSET or CHANNELS, End Site with children or channels, no ROOT, no MOTION).
Result<std::vector<Joint>> read_hierarchy(const std::vector<TokenLine>& lines, std::size_t& at);

struct MotionHeader {
  std::size_t frame_count = 0;  // "Frames:"
  double frame_time = 0;        // "Frame Time:", seconds
  std::size_t first_line = 0;   // index into the lines of the first frame line
  std::size_t lines_after = 0;  // lines after the declared frames (ignored, told in a warning)
};

// "Frames: N" and "Frame Time: T" from lines[at] (the line after MOTION). Errors: kMalformedFile (a missing
// or malformed line, fewer frame lines than declared), kEmptyInput (0 frames), kTooLarge.
Result<MotionHeader> read_motion_header(const std::vector<TokenLine>& lines, std::size_t at,
                                        const std::vector<Joint>& joints, int channel_count);

// Each frame line's values posed into take.positions (#frames by 3·#joints, sized by the caller), in file
// units and axes. Errors: kMalformedFile (the wrong number of values, naming the joint they run out in; a
// value that is not a finite number).
std::optional<Error> read_frames(const std::vector<TokenLine>& lines, const MotionHeader& header,
                                 const std::vector<Joint>& joints, int channel_count, Take& take);

// The median over frames of the joints' extent along the up axis (1 for Y, 2 for Z), in file units.
double median_height(const Take& take, int up);

struct LengthUnitChoice {
  double metres = 0;  // per file unit
  std::string name;
};
// The unit among m, cm, mm, in and in/0.45 that makes `height` (file units) nearest 1.45 m on a log scale, or
// cm when the skeleton has no height; told in warnings.
LengthUnitChoice guess_length_unit(double height, std::vector<std::string>& warnings);

}  // namespace keypose::bvh
