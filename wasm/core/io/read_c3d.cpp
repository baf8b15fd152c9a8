#include "core/io/read_c3d.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace keypose {

namespace {

constexpr std::size_t kBlock = 512;

enum class Processor { kIntel = 84, kDec = 85, kMips = 86 };

// Reads numbers in the file's processor format; every access is bounds-checked by the caller.
struct Decoder {
  const std::uint8_t* d = nullptr;
  std::size_t n = 0;
  Processor proc = Processor::kIntel;

  bool fits(std::size_t offset, std::size_t length) const { return offset <= n && length <= n - offset; }
  std::uint16_t u16(std::size_t o) const {
    return proc == Processor::kMips ? static_cast<std::uint16_t>(d[o] << 8 | d[o + 1])
                                    : static_cast<std::uint16_t>(d[o + 1] << 8 | d[o]);
  }
  std::int16_t i16(std::size_t o) const { return static_cast<std::int16_t>(u16(o)); }
  double f32(std::size_t o) const {
    if (proc == Processor::kDec) {
      // VAX F_floating: two little-endian 16-bit words, the first holding sign, exponent and the high
      // mantissa; exponent bias 128 with the binary point before the hidden bit, so value = IEEE / 4.
      const std::uint32_t bits = static_cast<std::uint32_t>(d[o + 1]) << 24 |
                                 static_cast<std::uint32_t>(d[o]) << 16 |
                                 static_cast<std::uint32_t>(d[o + 3]) << 8 | d[o + 2];
      const int exponent = static_cast<int>(bits >> 23 & 0xff);
      if (exponent == 0) return 0.0;  // zero (or a reserved operand, read as zero)
      const double mantissa = 1.0 + static_cast<double>(bits & 0x7fffff) / 8388608.0;
      const double value = std::ldexp(mantissa, exponent - 129);
      return (bits >> 31) ? -value : value;
    }
    std::uint32_t bits =
        proc == Processor::kMips
            ? (static_cast<std::uint32_t>(d[o]) << 24 | static_cast<std::uint32_t>(d[o + 1]) << 16 |
               static_cast<std::uint32_t>(d[o + 2]) << 8 | d[o + 3])
            : (static_cast<std::uint32_t>(d[o + 3]) << 24 | static_cast<std::uint32_t>(d[o + 2]) << 16 |
               static_cast<std::uint32_t>(d[o + 1]) << 8 | d[o]);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
};

struct Parameter {
  int type = 0;           // -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;  // as in the file
  std::size_t data = 0;   // offset of the first element
  std::size_t count = 0;  // number of elements
};

using Parameters = std::map<std::string, Parameter>;  // "GROUP:NAME", upper case

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\0' || s[b] == '\t')) ++b;
  while (e > b &&
         (s[e - 1] == ' ' || s[e - 1] == '\0' || s[e - 1] == '\t' || s[e - 1] == '\r' || s[e - 1] == '\n'))
    --e;
  return s.substr(b, e - b);
}

// Walks the parameter section. Entries are chained by their "offset to next" word, which is also how a
// parameter missing its description-length byte (mocap36.c3d) is read correctly: the description is only
// looked for when the chain leaves room for it, and it is never needed.
Parameters parse_parameters(const Decoder& dec, std::size_t start, std::size_t end,
                            std::vector<std::string>& warnings) {
  std::map<int, std::string> group_names;
  struct Pending {
    int group;
    std::string name;
    Parameter p;
  };
  std::vector<Pending> pending;
  std::size_t o = start;
  for (int guard = 0; guard < 100000 && o + 2 <= end; ++guard) {
    const int name_length = static_cast<std::int8_t>(dec.d[o]);
    const int id = static_cast<std::int8_t>(dec.d[o + 1]);
    if (name_length == 0 || id == 0) break;                                 // end of section
    const std::size_t n = static_cast<std::size_t>(std::abs(name_length));  // negative = locked
    if (o + 2 + n + 2 > end) {
      warnings.push_back("C3D: parameter section ends inside an entry at byte " + std::to_string(o));
      break;
    }
    std::string name(reinterpret_cast<const char*>(dec.d + o + 2), n);
    name = upper(trim(name));
    const std::size_t offset_word = o + 2 + n;
    const int offset = dec.i16(offset_word);
    const std::size_t next = offset > 0 ? offset_word + static_cast<std::size_t>(offset) : 0;
    const std::size_t limit = (next > 0 && next <= end) ? next : end;
    if (id < 0) {
      group_names[-id] = name;
    } else {
      std::size_t p = offset_word + 2;
      bool ok = p + 2 <= limit;
      Parameter param;
      if (ok) {
        param.type = static_cast<std::int8_t>(dec.d[p]);
        const int ndims = dec.d[p + 1];
        p += 2;
        ok =
            p + ndims <= limit && (param.type == -1 || param.type == 1 || param.type == 2 || param.type == 4);
        if (ok) {
          param.count = 1;
          for (int k = 0; k < ndims; ++k) {
            param.dims.push_back(dec.d[p + k]);
            param.count *= dec.d[p + k];
          }
          p += ndims;
          param.data = p;
          ok = param.count * static_cast<std::size_t>(std::abs(param.type)) <= limit - p;
        }
      }
      if (ok) {
        pending.push_back({id, name, param});
      } else {
        warnings.push_back("C3D: parameter " + name + " (group " + std::to_string(id) +
                           ") is malformed and was ignored");
      }
    }
    if (next == 0 || next <= o || next > end) break;  // 0 marks the last entry
    o = next;
  }
  Parameters params;
  for (auto& e : pending) {
    auto g = group_names.find(e.group);
    const std::string group = g != group_names.end() ? g->second : "GROUP" + std::to_string(e.group);
    params.emplace(group + ":" + e.name, std::move(e.p));
  }
  return params;
}

struct ParamReader {
  const Decoder& dec;
  const Parameters& params;

  const Parameter* find(const std::string& key) const {
    auto it = params.find(key);
    return it == params.end() ? nullptr : &it->second;
  }
  // The first element as a number, whatever its stored type.
  std::optional<double> number(const std::string& key, std::size_t index = 0) const {
    const Parameter* p = find(key);
    if (!p || index >= p->count) return std::nullopt;
    switch (p->type) {
      case 1:
        return dec.d[p->data + index];
      case 2:
        return dec.i16(p->data + 2 * index);
      case 4:
        return dec.f32(p->data + 4 * index);
      default:
        return std::nullopt;
    }
  }
  // An unsigned 16-bit count. Some writers store counts as floats or bytes; those are accepted too.
  std::optional<std::uint16_t> word(const std::string& key, std::size_t index = 0) const {
    const Parameter* p = find(key);
    if (!p || index >= p->count) return std::nullopt;
    if (p->type == 2) return dec.u16(p->data + 2 * index);
    if (p->type == 1) return dec.d[p->data + index];
    if (p->type == 4) {
      const double v = dec.f32(p->data + 4 * index);
      if (!std::isfinite(v) || v < 0 || v > 65535) return std::nullopt;
      return static_cast<std::uint16_t>(std::lround(v));
    }
    return std::nullopt;
  }
  // Character parameter as strings: dims[0] is the length, the rest the count.
  std::optional<std::vector<std::string>> strings(const std::string& key) const {
    const Parameter* p = find(key);
    if (!p || p->type != -1) return std::nullopt;
    std::vector<std::string> out;
    if (p->dims.empty()) {
      out.push_back(trim(std::string(reinterpret_cast<const char*>(dec.d + p->data), p->count)));
      return out;
    }
    const std::size_t length = static_cast<std::size_t>(p->dims[0]);
    if (length == 0) return out;
    const std::size_t n = p->count / length;
    for (std::size_t i = 0; i < n; ++i)
      out.push_back(trim(std::string(reinterpret_cast<const char*>(dec.d + p->data + i * length), length)));
    return out;
  }
  std::optional<std::string> text(const std::string& key) const {
    auto s = strings(key);
    if (!s || s->empty()) return std::nullopt;
    return (*s)[0];
  }
};

// Rotation taking the file's up axis (sign, axis index) to +Z; proper (det +1), keeps X where it can.
void to_z_up(double& x, double& y, double& z, char axis, bool negative) {
  const double ox = x, oy = y, oz = z;
  if (axis == 'y') {
    if (!negative) {
      x = ox;
      y = -oz;
      z = oy;
    }  // +90° about X
    else {
      x = ox;
      y = oz;
      z = -oy;
    }  // -90° about X
  } else if (axis == 'x') {
    if (!negative) {
      x = -oz;
      y = oy;
      z = ox;
    }  // -90° about Y
    else {
      x = oz;
      y = oy;
      z = -ox;
    }  // +90° about Y
  } else if (negative) {
    x = ox;
    y = -oy;
    z = -oz;  // 180° about X
  }
}

Error fail(ErrorCode code, const std::string& message) {
  return make_error(code, "C3D: " + message);
}

}  // namespace

bool looks_like_c3d(ByteView bytes) {
  return bytes.data != nullptr && bytes.size >= kBlock && bytes.data[1] == 0x50 && bytes.data[0] >= 2;
}

Result<Take> read_c3d(ByteView bytes) {
  if (bytes.data == nullptr || bytes.size == 0) return fail(ErrorCode::kEmptyInput, "the input is empty");
  if (bytes.size < 2 || bytes.data[1] != 0x50)
    return fail(ErrorCode::kUnsupportedFormat, "not a C3D file (header byte 2 is not the key 0x50)");
  if (bytes.size < kBlock)
    return fail(ErrorCode::kMalformedFile, "header: the file holds " + std::to_string(bytes.size) +
                                               " bytes, less than the 512-byte header block");
  Take take;
  take.format = "c3d";
  std::vector<std::string>& warnings = take.warnings;

  Decoder dec{bytes.data, bytes.size, Processor::kIntel};
  const std::size_t param_block = bytes.data[0];
  if (param_block < 2)
    return fail(ErrorCode::kMalformedFile, "header: the parameter section pointer (byte 1) is " +
                                               std::to_string(param_block) + ", it must be 2 or more");
  const std::size_t param_start = (param_block - 1) * kBlock;
  if (!dec.fits(param_start, 4))
    return fail(ErrorCode::kMalformedFile, "parameter section: block " + std::to_string(param_block) +
                                               " is beyond the end of the file (" +
                                               std::to_string(bytes.size) + " bytes)");
  const int processor = bytes.data[param_start + 3];
  if (processor == 84 || processor == 85 || processor == 86) {
    dec.proc = static_cast<Processor>(processor);
  } else {
    // Some writers leave this byte 0; the header's point count tells the byte order.
    const std::uint16_t le = static_cast<std::uint16_t>(bytes.data[3] << 8 | bytes.data[2]);
    const std::uint16_t be = static_cast<std::uint16_t>(bytes.data[2] << 8 | bytes.data[3]);
    dec.proc = (be < le) ? Processor::kMips : Processor::kIntel;
    warnings.push_back("C3D: parameter section: unknown processor type " + std::to_string(processor) +
                       ", assumed " + (dec.proc == Processor::kMips ? "SGI/MIPS (big-endian)" : "Intel"));
  }

  // Header words (1-based word numbers as in the specification).
  const std::uint16_t h_points = dec.u16(2);
  const std::uint16_t h_analog_per_frame = dec.u16(4);
  const std::uint16_t h_first = dec.u16(6);
  const std::uint16_t h_last = dec.u16(8);
  const double h_scale = dec.f32(12);
  const std::uint16_t h_data_start = dec.u16(16);
  const std::uint16_t h_analog_samples = dec.u16(18);
  const double h_rate = dec.f32(20);

  // The section's block count (byte 3) is wrong in some files (Dance.c3d says 3 of 6): the section runs at
  // least to the header's data start; the entry chain and its terminator decide where it really ends.
  const std::size_t param_blocks = bytes.data[param_start + 2];
  std::size_t param_end = param_start + std::max<std::size_t>(param_blocks, 1) * kBlock;
  if (h_data_start > param_block)
    param_end = std::max(param_end, (static_cast<std::size_t>(h_data_start) - 1) * kBlock);
  param_end = std::min(param_end, bytes.size);
  const Parameters params = parse_parameters(dec, param_start + 4, param_end, warnings);
  const ParamReader pr{dec, params};

  // Points per frame.
  std::size_t used = h_points;
  if (auto u = pr.word("POINT:USED")) {
    if (*u != h_points)
      warnings.push_back("C3D: POINT:USED is " + std::to_string(*u) + " but the header says " +
                         std::to_string(h_points) + " points; used POINT:USED");
    used = *u;
  } else {
    warnings.push_back("C3D: POINT:USED is missing; used the header's point count " +
                       std::to_string(h_points));
  }
  if (used == 0) return fail(ErrorCode::kEmptyInput, "POINT:USED is 0: the file holds no 3D points");

  // Scale: its sign says integer (positive) or float (negative) data.
  double scale = h_scale;
  if (auto s = pr.number("POINT:SCALE")) scale = *s;
  if (!std::isfinite(scale) || scale == 0) {
    if (std::isfinite(h_scale) && h_scale != 0) {
      warnings.push_back("C3D: POINT:SCALE is 0 or not a number; used the header's scale");
      scale = h_scale;
    } else {
      return fail(ErrorCode::kMalformedFile, "POINT:SCALE is 0 or not a number and so is the header's scale");
    }
  }
  const bool is_float = scale < 0;
  const std::size_t word_bytes = is_float ? 4 : 2;

  // Frame rate.
  double rate = h_rate;
  if (auto r = pr.number("POINT:RATE")) {
    if (std::isfinite(*r) && *r > 0)
      rate = *r;
    else
      warnings.push_back("C3D: POINT:RATE is not positive; used the header's rate");
  }
  if (!std::isfinite(rate) || rate <= 0)
    return fail(ErrorCode::kMalformedFile, "POINT:RATE and the header's frame rate are both 0 or invalid");
  take.fps = rate;

  // Data start: POINT:DATA_START, else the header's word 9 (PhoeniX files write DATA_START = 0).
  const std::size_t first_valid_block = param_block + 1;  // data cannot start inside the header or parameters
  auto plausible_block = [&](std::size_t b) {
    return b >= first_valid_block && (b - 1) * kBlock <= bytes.size;
  };
  std::size_t data_block = 0;
  if (auto ds = pr.word("POINT:DATA_START")) {
    if (plausible_block(*ds)) {
      data_block = *ds;
      if (*ds != h_data_start)
        warnings.push_back("C3D: POINT:DATA_START is block " + std::to_string(*ds) + " but the header says " +
                           std::to_string(h_data_start) + "; used POINT:DATA_START");
    } else if (plausible_block(h_data_start)) {
      data_block = h_data_start;
      warnings.push_back("C3D: POINT:DATA_START is " + std::to_string(*ds) +
                         ", not a valid block; used the header's data start (block " +
                         std::to_string(h_data_start) + ")");
    } else {
      return fail(ErrorCode::kMalformedFile, "POINT:DATA_START is " + std::to_string(*ds) +
                                                 " and the header's data-start word is " +
                                                 std::to_string(h_data_start) + ": no valid data section");
    }
  } else if (plausible_block(h_data_start)) {
    data_block = h_data_start;
  } else {
    return fail(ErrorCode::kMalformedFile,
                "POINT:DATA_START is missing and the header's data-start word is " +
                    std::to_string(h_data_start) + ": no valid data section");
  }
  const std::size_t data_start = (data_block - 1) * kBlock;
  const std::size_t data_bytes = bytes.size - data_start;

  // Frame count: POINT:FRAMES is a 16-bit word; at 65535 (or "negative") it overflowed and the 32-bit
  // TRIAL:ACTUAL_START/END_FIELD pair, POINT:LONG_FRAMES or the header's first/last frame tell the truth.
  const std::size_t header_frames = h_last >= h_first ? static_cast<std::size_t>(h_last - h_first + 1) : 0;
  std::size_t frames = header_frames;
  std::string frames_source = "the header's first/last frame";
  auto trial_frames = [&]() -> std::optional<std::size_t> {
    auto s0 = pr.word("TRIAL:ACTUAL_START_FIELD", 0), s1 = pr.word("TRIAL:ACTUAL_START_FIELD", 1);
    auto e0 = pr.word("TRIAL:ACTUAL_END_FIELD", 0), e1 = pr.word("TRIAL:ACTUAL_END_FIELD", 1);
    if (!s0 || !e0) return std::nullopt;
    const std::uint64_t start = *s0 + (s1 ? static_cast<std::uint64_t>(*s1) << 16 : 0);
    const std::uint64_t end = *e0 + (e1 ? static_cast<std::uint64_t>(*e1) << 16 : 0);
    if (end < start) return std::nullopt;
    return static_cast<std::size_t>(
        std::min<std::uint64_t>(end - start + 1, std::numeric_limits<std::uint32_t>::max()));
  };
  if (auto f = pr.word("POINT:FRAMES")) {
    const bool overflow = *f == 0xffff || static_cast<std::int16_t>(*f) < 0;
    if (!overflow) {
      frames = *f;
      frames_source = "POINT:FRAMES";
    } else if (auto t = trial_frames()) {
      frames = *t;
      frames_source = "TRIAL:ACTUAL_START_FIELD/ACTUAL_END_FIELD";
    } else if (auto lf = pr.number("POINT:LONG_FRAMES");
               lf && std::isfinite(*lf) && *lf >= 1 && *lf < 4.3e9) {
      frames = static_cast<std::size_t>(*lf);
      frames_source = "POINT:LONG_FRAMES";
    } else if (*f != 0xffff) {
      frames = *f;  // 32768..65534 read as unsigned
      frames_source = "POINT:FRAMES";
    } else {
      warnings.push_back("C3D: POINT:FRAMES is 65535 (16-bit overflow); used the header's frame range");
    }
  } else {
    warnings.push_back("C3D: POINT:FRAMES is missing; used the header's first/last frame");
  }
  if (frames == 0) return fail(ErrorCode::kEmptyInput, frames_source + " says the file holds 0 frames");

  // Analog samples interleaved after each frame's points: ANALOG:USED channels × samples per point frame.
  // The header's word 3 holds the same product in 16 bits; when the two disagree, the one whose frames fill
  // the data section (to within its last block) wins.
  std::size_t analog_per_frame = h_analog_per_frame;
  auto frame_size = [&](std::size_t analog) {
    return static_cast<std::uint64_t>(used) * 4 * word_bytes +
           static_cast<std::uint64_t>(analog) * word_bytes;
  };
  if (auto au = pr.word("ANALOG:USED")) {
    std::size_t samples = h_analog_samples;
    if (auto ar = pr.number("ANALOG:RATE"); ar && std::isfinite(*ar) && *ar > 0) {
      const double ratio = *ar / rate;
      if (ratio >= 0.5 && ratio < 65536) samples = static_cast<std::size_t>(std::lround(ratio));
    }
    const std::size_t from_params = static_cast<std::size_t>(*au) * samples;
    if (from_params != h_analog_per_frame) {
      auto fills = [&](std::size_t analog) {
        const std::uint64_t need = frame_size(analog) * frames;
        return need <= data_bytes && data_bytes - need < kBlock;
      };
      const bool use_params = fills(from_params) && !fills(h_analog_per_frame);
      if (use_params) analog_per_frame = from_params;
      warnings.push_back("C3D: ANALOG:USED × samples per frame is " + std::to_string(from_params) +
                         " but the header says " + std::to_string(h_analog_per_frame) +
                         " analog values per frame; used " + (use_params ? "the parameters" : "the header"));
    }
  }

  const std::uint64_t frame_bytes = frame_size(analog_per_frame);
  const std::size_t complete = static_cast<std::size_t>(data_bytes / frame_bytes);
  if (frames > complete) {
    const std::string what = frames_source + " says " + std::to_string(frames) + " frames of " +
                             std::to_string(used) + " markers but the data section holds " +
                             std::to_string(data_bytes) + " bytes (" + std::to_string(frame_bytes) +
                             " bytes a frame, " + std::to_string(complete) + " complete frames)";
    // Fewer than half the frames: the counts (not the file's length) are wrong, and reading would give
    // garbage.
    if (complete == 0 || complete * 2 < frames) return fail(ErrorCode::kMalformedFile, what);
    warnings.push_back("C3D: " + what + "; read the " + std::to_string(complete) +
                       " complete frames (the file may be truncated)");
    frames = complete;
  }

  // Labels: POINT:LABELS, then LABELS2, LABELS3, ... (255 per parameter).
  std::vector<std::string> labels;
  if (auto l = pr.strings("POINT:LABELS")) {
    labels = *l;
    for (int k = 2; k < 1000; ++k) {
      auto more = pr.strings("POINT:LABELS" + std::to_string(k));
      if (!more) break;
      labels.insert(labels.end(), more->begin(), more->end());
    }
    if (labels.size() != used)
      warnings.push_back(
          "C3D: POINT:LABELS has " + std::to_string(labels.size()) + " entries but POINT:USED is " +
          std::to_string(used) +
          (labels.size() < used ? "; unnamed points got names M###" : "; extra labels ignored"));
  } else {
    warnings.push_back("C3D: POINT:LABELS is missing; points named M001, M002, ...");
  }
  labels.resize(std::min(labels.size(), used));
  for (std::size_t i = labels.size(); i < used; ++i) {
    std::string name = std::to_string(i + 1);
    labels.push_back("M" + std::string(name.size() < 3 ? 3 - name.size() : 0, '0') + name);
  }
  take.labels = labels;

  // Subject: the "name:" prefix shared by the labels (Vicon), else the only SUBJECTS:NAMES entry.
  std::map<std::string, int> prefixes;
  for (const auto& l : labels) {
    const auto colon = l.find(':');
    if (colon != std::string::npos && colon > 0) ++prefixes[l.substr(0, colon)];
  }
  if (!prefixes.empty()) {
    auto best = std::max_element(prefixes.begin(), prefixes.end(),
                                 [](const auto& a, const auto& b) { return a.second < b.second; });
    take.subject = best->first;
    if (prefixes.size() > 1)
      warnings.push_back("C3D: the labels carry " + std::to_string(prefixes.size()) +
                         " subject prefixes; subject is the most frequent, '" + best->first + "'");
  } else if (auto names = pr.strings("SUBJECTS:NAMES"); names && names->size() == 1) {
    take.subject = (*names)[0];
  }

  // Units.
  double unit = 0.001;
  take.source_unit = "mm";
  if (auto u = pr.text("POINT:UNITS")) {
    const std::string s = upper(*u);
    if (s == "MM")
      unit = 0.001, take.source_unit = "mm";
    else if (s == "CM")
      unit = 0.01, take.source_unit = "cm";
    else if (s == "M")
      unit = 1.0, take.source_unit = "m";
    else if (s == "DM")
      unit = 0.1, take.source_unit = "dm";
    else if (s == "IN" || s == "INCH")
      unit = 0.0254, take.source_unit = "in";
    else
      warnings.push_back("C3D: POINT:UNITS is '" + *u + "', not a known length unit; assumed mm");
  } else {
    warnings.push_back("C3D: POINT:UNITS is missing; assumed mm");
  }

  // Up axis: the one POINT:Y_SCREEN points up the screen ("+Z" for Vicon, the default).
  char up = 'z';
  bool up_negative = false;
  if (auto ys = pr.text("POINT:Y_SCREEN")) {
    const std::string s = upper(*ys);
    if (s.size() == 2 && (s[0] == '+' || s[0] == '-') && (s[1] == 'X' || s[1] == 'Y' || s[1] == 'Z')) {
      up = static_cast<char>(std::tolower(static_cast<unsigned char>(s[1])));
      up_negative = s[0] == '-';
    } else {
      warnings.push_back("C3D: POINT:Y_SCREEN is '" + *ys + "', not an axis; assumed +Z up");
    }
  }
  take.source_up_axis = up;
  if (up_negative)
    warnings.push_back(std::string("C3D: POINT:Y_SCREEN is -") + up +
                       ": the file is upside down; rotated so that Z is up");

  // Points: X, Y, Z and a residual word per point; integer data are scaled, float data are in units.
  const Eigen::Index nf = static_cast<Eigen::Index>(frames);
  const Eigen::Index nm = static_cast<Eigen::Index>(used);
  take.positions = MatrixRX::Zero(nf, 3 * nm);
  take.valid = ValidityRX::Zero(nf, nm);
  std::size_t non_finite = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const std::size_t base = data_start + static_cast<std::size_t>(f) * frame_bytes;
    for (Eigen::Index m = 0; m < nm; ++m) {
      const std::size_t o = base + static_cast<std::size_t>(m) * 4 * word_bytes;
      double x, y, z;
      bool ok;
      if (is_float) {
        x = dec.f32(o), y = dec.f32(o + 4), z = dec.f32(o + 8);
        const double residual = dec.f32(o + 12);
        ok = std::isfinite(residual) && residual > -0.5;  // the residual word, as a float, is -1 when invalid
      } else {
        x = dec.i16(o) * scale, y = dec.i16(o + 2) * scale, z = dec.i16(o + 4) * scale;
        ok = dec.i16(o + 6) >= 0;  // the high byte is the camera mask; its sign bit marks an invalid sample
      }
      if (ok && !(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) {
        ok = false;
        ++non_finite;
      }
      if (!ok) continue;
      x *= unit, y *= unit, z *= unit;
      to_z_up(x, y, z, up, up_negative);
      take.positions(f, 3 * m) = x;
      take.positions(f, 3 * m + 1) = y;
      take.positions(f, 3 * m + 2) = z;
      take.valid(f, m) = 1;
    }
  }
  if (non_finite > 0)
    warnings.push_back("C3D: " + std::to_string(non_finite) +
                       " samples held non-finite coordinates; marked invalid");
  return take;
}

}  // namespace keypose
