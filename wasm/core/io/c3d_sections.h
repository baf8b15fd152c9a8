// The sections of a C3D file (c3d.org specification), read one by one as ezc3d splits its classes: the
// header block, the parameter section, then what the points need from both (their layout, the frame count,
// the analog samples interleaved with them, their labels, unit and up axis) and the points themselves.
// read_c3d.cpp composes them. Each takes the warnings list of the Take being read; every message starts
// "C3D: " and names the section or parameter at fault.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/io/bytes.h"
#include "core/io/c3d_decoder.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose::c3d {

constexpr std::size_t kBlock = 512;

inline Error fail(ErrorCode code, const std::string& message) {
  return make_error(code, "C3D: " + message);
}

// The header block's words (1-based word numbers of the specification in the comments) and where the
// parameter section is; `dec` reads in the processor format the parameter section declares.
struct Header {
  Decoder dec;
  std::size_t param_block = 0;         // byte 1: the parameter section's first block (1-based)
  std::size_t param_start = 0;         // its byte offset
  std::uint16_t points = 0;            // word 2
  std::uint16_t analog_per_frame = 0;  // word 3: analog values per point frame
  std::uint16_t first_frame = 0;       // word 4
  std::uint16_t last_frame = 0;        // word 5
  double scale = 0;                    // words 7-8
  std::uint16_t data_start = 0;        // word 9: the data section's first block
  std::uint16_t analog_samples = 0;    // word 10: analog samples per point frame
  double rate = 0;                     // words 11-12: point frames per second
};

// Errors: kEmptyInput, kUnsupportedFormat (byte 2 is not the key 0x50), kMalformedFile (under 512 bytes, a
// parameter pointer before block 2 or beyond the file). An unknown processor byte is a warning: the
// header's point count then tells the byte order.
Result<Header> read_header(ByteView bytes, std::vector<std::string>& warnings);

struct Parameter {
  int type = 0;           // -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;  // as in the file
  std::size_t data = 0;   // offset of the first element
  std::size_t count = 0;  // number of elements
};

// The parameters by "GROUP:NAME" (upper case), read with the file's decoder.
struct Parameters {
  Decoder dec;
  std::map<std::string, Parameter> entries;

  const Parameter* find(const std::string& key) const;
  // The element as a number, whatever its stored type; nullopt when absent or of character type.
  std::optional<double> number(const std::string& key, std::size_t index = 0) const;
  // An unsigned 16-bit count. Some writers store counts as floats or bytes; those are accepted too.
  std::optional<std::uint16_t> word(const std::string& key, std::size_t index = 0) const;
  // A character parameter as strings (dims[0] is the length, the rest the count), trimmed of padding.
  std::optional<std::vector<std::string>> strings(const std::string& key) const;
  std::optional<std::string> text(const std::string& key) const;  // its first string
};

// Walks the parameter section's entry chain; malformed entries are skipped with a warning.
Parameters read_parameters(ByteView bytes, const Header& header, std::vector<std::string>& warnings);

// What a frame of points looks like and where the frames start.
struct PointLayout {
  std::size_t used = 0;        // points per frame: POINT:USED, else the header's count
  double scale = 0;            // POINT:SCALE (else the header's): negative for float data
  bool is_float = false;       // scale < 0
  std::size_t word_bytes = 2;  // 4 for float data
  double rate = 0;             // POINT:RATE, else the header's
  std::size_t data_start = 0;  // byte offset of the first frame (POINT:DATA_START, else header word 9)
  std::size_t data_bytes = 0;  // bytes from data_start to the end of the file

  // Bytes of one frame: 4 words (X, Y, Z, residual) a point, then the analog values.
  std::uint64_t frame_bytes(std::size_t analog_per_frame) const {
    return static_cast<std::uint64_t>(used) * 4 * word_bytes +
           static_cast<std::uint64_t>(analog_per_frame) * word_bytes;
  }
};

// Errors: kEmptyInput (no points), kMalformedFile (no usable scale, rate or data start).
Result<PointLayout> point_layout(ByteView bytes, const Header& header, const Parameters& params,
                                 std::vector<std::string>& warnings);

struct FrameCount {
  std::size_t frames = 0;
  std::string source;  // the parameter (or header words) the count came from, for messages
};

// POINT:FRAMES is a 16-bit word; at 65535 (or "negative") it overflowed and the 32-bit
// TRIAL:ACTUAL_START/END_FIELD pair, POINT:LONG_FRAMES or the header's first/last frame tell the truth.
// Errors: kEmptyInput (0 frames).
Result<FrameCount> frame_count(const Header& header, const Parameters& params,
                               std::vector<std::string>& warnings);

// Analog values interleaved after each frame's points: ANALOG:USED × samples per point frame (ANALOG:RATE /
// POINT:RATE, else header word 10); the header's word 3 holds the same product in 16 bits. When the two
// disagree, the one whose frames fill the data section (to within its last block) wins.
std::size_t analog_per_frame(const Header& header, const Parameters& params, const PointLayout& layout,
                             std::size_t frames, std::vector<std::string>& warnings);

// POINT:LABELS, then LABELS2, LABELS3, ... (255 per parameter); exactly layout.used names, the missing ones
// M001, M002, ...
std::vector<std::string> point_labels(const Parameters& params, std::size_t used,
                                      std::vector<std::string>& warnings);

// The "name:" prefix shared by the labels (Vicon; the most frequent when there are several), else the only
// SUBJECTS:NAMES entry, else empty.
std::string subject_of(const std::vector<std::string>& labels, const Parameters& params,
                       std::vector<std::string>& warnings);

// Where the points are: POINT:UNITS (default mm) and the up axis POINT:Y_SCREEN points along ("+Z" for
// Vicon, the default).
struct PointSpace {
  std::string unit = "mm";
  double metres = 0.001;  // per unit
  char up = 'z';
  bool up_negative = false;
};
PointSpace point_space(const Parameters& params, std::vector<std::string>& warnings);

// The points of `frames` frames into take.positions (metres, Z up) and take.valid: integer data are scaled
// by layout.scale, float data are in units; a negative residual word marks an invalid sample, and so do
// non-finite coordinates (counted in a warning).
void read_points(const Parameters& params, const PointLayout& layout, std::uint64_t frame_bytes,
                 std::size_t frames, const PointSpace& space, Take& take);

}  // namespace keypose::c3d
