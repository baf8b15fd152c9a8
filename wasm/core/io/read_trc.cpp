#include "core/io/read_trc.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/rotation_to_z_up.h"
#include "core/io/text.h"
#include "core/io/tokenize_lines.h"
#include "core/io/units.h"

namespace keypose {

namespace {

using Line = TextLine;

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

bool blank(std::string_view s) {
  return trim(s).empty();
}

// Tab-separated fields; a line without tabs (some exporters use spaces) splits on runs of spaces.
std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  if (line.find('\t') != std::string_view::npos) {
    std::size_t start = 0;
    for (std::size_t i = 0; i <= line.size(); ++i) {
      if (i == line.size() || line[i] == '\t') {
        fields.push_back(trim(line.substr(start, i - start)));
        start = i + 1;
      }
    }
  } else {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_space(line[i])) ++i;
      const std::size_t start = i;
      while (i < line.size() && !is_space(line[i])) ++i;
      if (i > start) fields.push_back(line.substr(start, i - start));
    }
  }
  return fields;
}

// Locale-independent enough for C locale (the core never sets one); false when not a whole number.
// std::from_chars first (a few times faster than strtod, and TRC bodies are hundreds of thousands of
// numbers: measured, strtod was a third of indexing a one-minute 120 fps take); strtod for what it does not
// take (a leading '+', hex, inf/nan, out of range), so the same texts parse to the same values.
bool parse_number(std::string_view field, double& value) {
  if (field.empty() || field.size() > 64) return false;
#if defined(__cpp_lib_to_chars)  // libstdc++ 11+; emscripten 3.1.6's libc++ has no floating-point from_chars
  const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec == std::errc() && ptr == field.data() + field.size()) return true;
#endif
  char buffer[80];
  std::copy(field.begin(), field.end(), buffer);
  buffer[field.size()] = '\0';
  char* end = nullptr;
  value = std::strtod(buffer, &end);
  return end == buffer + field.size();
}

bool is_missing(std::string_view field) {
  if (field.empty()) return true;
  // Every spelling below has an n: a field without one (any number) is not missing, and needs no copy.
  if (field.find_first_of("nN") == std::string_view::npos) return false;
  const std::string s = to_lower(field);
  return s == "nan" || s == "-nan" || s == "+nan" || s == "-1.#ind" || s == "1.#qnan";
}

Error fail(ErrorCode code, std::size_t line, const std::string& message) {
  return make_error(code, "TRC line " + std::to_string(line) + ": " + message);
}

}  // namespace

bool looks_like_trc(ByteView bytes) {
  std::string_view text = bytes.text();
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return trim(text).substr(0, 12) == "PathFileType";
}

Result<Take> read_trc(ByteView bytes) {
  return read_trc(bytes, TrcOptions{});
}

Result<Take> read_trc(ByteView bytes, const TrcOptions& options) {
  std::string_view text = bytes.data ? bytes.text() : std::string_view{};
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  if (blank(text)) return make_error(ErrorCode::kEmptyInput, "TRC: the input is empty");
  if (!looks_like_trc(ByteView(reinterpret_cast<const std::uint8_t*>(text.data()), text.size())))
    return make_error(ErrorCode::kUnsupportedFormat,
                      "TRC: not a TRC file (line 1 does not start with PathFileType)");

  const std::vector<Line> lines = split_lines(text);
  Take take;
  take.format = "trc";
  auto& warnings = take.warnings;

  // Lines 2 and 3: header names and their values.
  if (lines.size() < 3 || blank(lines[1].text) || blank(lines[2].text))
    return fail(ErrorCode::kMalformedFile, std::min<std::size_t>(lines.size() + 1, 3),
                "missing the header (DataRate CameraRate NumFrames NumMarkers Units ...) and its values");
  const auto names = split_fields(lines[1].text);
  const auto values = split_fields(lines[2].text);
  std::map<std::string, std::string_view> header;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
    if (!names[i].empty()) header[to_lower(names[i])] = values[i];
  if (header.find("datarate") == header.end() && header.find("numframes") == header.end() &&
      header.find("nummarkers") == header.end())
    return fail(ErrorCode::kMalformedFile, 2,
                "expected header names (DataRate CameraRate NumFrames NumMarkers Units ...), found '" +
                    std::string(trim(lines[1].text).substr(0, 60)) + "'");
  auto header_number = [&](const char* key, double& out) -> bool {
    auto it = header.find(key);
    return it != header.end() && parse_number(it->second, out) && std::isfinite(out);
  };

  // Units.
  double unit = 0.001;
  take.source_unit = "mm";
  if (auto it = header.find("units"); it != header.end() && !it->second.empty()) {
    if (const auto u = find_length_unit(it->second))
      unit = u->metres, take.source_unit = std::string(u->name);
    else
      warnings.push_back("TRC line 3: Units is '" + std::string(it->second) +
                         "', not a known length unit; assumed mm");
  } else {
    warnings.push_back("TRC line 3: no Units value; assumed mm");
  }

  // Up axis: TRC has none; an "UpAxis" header column (not standard) overrides the option.
  char up = static_cast<char>(std::tolower(static_cast<unsigned char>(options.up_axis)));
  if (auto it = header.find("upaxis"); it != header.end() && !it->second.empty()) {
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(it->second.back())));
    if (c == 'x' || c == 'y' || c == 'z') up = c;
  }
  if (up != 'x' && up != 'y' && up != 'z') up = 'y';
  take.source_up_axis = up;
  const Eigen::Matrix3d to_z_up = rotation_to_z_up(up);

  // Line 4: Frame# Time NAME <empty> <empty> NAME ...; line 5: X1 Y1 Z1 ...
  if (lines.size() < 4)
    return fail(ErrorCode::kMalformedFile, 4, "missing the marker-name row (Frame# Time ...)");
  const auto name_fields = split_fields(lines[3].text);
  if (name_fields.empty() || to_lower(name_fields[0]).rfind("frame", 0) != 0)
    return fail(ErrorCode::kMalformedFile, 4,
                "expected the marker-name row starting with Frame#, found '" +
                    std::string(trim(lines[3].text).substr(0, 60)) + "'");
  std::vector<std::string> labels;
  for (std::size_t i = 2; i < name_fields.size(); ++i)
    if (!name_fields[i].empty()) labels.emplace_back(name_fields[i]);
  double declared_markers = -1;
  const bool has_declared = header_number("nummarkers", declared_markers);
  if (labels.empty()) {
    if (!has_declared || declared_markers < 1)
      return make_error(ErrorCode::kEmptyInput,
                        "TRC: no markers (line 4 names none and NumMarkers is not positive)");
    if (declared_markers > static_cast<double>(text.size()))
      return fail(ErrorCode::kMalformedFile, 3,
                  "NumMarkers is " + std::to_string(static_cast<long long>(declared_markers)) +
                      ", more than the file could hold");
    for (int i = 0; i < static_cast<int>(declared_markers); ++i)
      labels.push_back("M" + std::to_string(i + 1));
    warnings.push_back("TRC line 4: no marker names; named them M1..M" + std::to_string(labels.size()));
  } else if (has_declared && static_cast<double>(labels.size()) != declared_markers) {
    warnings.push_back("TRC line 3: NumMarkers is " +
                       std::to_string(static_cast<long long>(declared_markers)) + " but line 4 names " +
                       std::to_string(labels.size()) + " markers; used the names");
  }
  const std::size_t markers = labels.size();
  const std::size_t expected = 3 * markers;

  // Data rows (from line 6; line 5 is the X1 Y1 Z1 row, a blank line often follows it).
  std::vector<float> data;  // the take's positions, float as Take keeps them
  std::vector<std::uint8_t> valid;
  std::vector<double> times;
  std::size_t non_finite = 0;
  for (std::size_t li = 5; li < lines.size(); ++li) {
    const Line& line = lines[li];
    if (blank(line.text)) continue;
    auto fields = split_fields(line.text);
    while (fields.size() > 2 + expected && fields.back().empty()) fields.pop_back();  // trailing tabs
    const std::size_t found = fields.size() >= 2 ? fields.size() - 2 : 0;
    if (found != expected)
      return fail(ErrorCode::kMalformedFile, line.number,
                  "expected " + std::to_string(expected) + " values, found " + std::to_string(found));
    double frame_number = 0, time = 0;
    if (!parse_number(fields[0], frame_number))
      return fail(ErrorCode::kMalformedFile, line.number,
                  "frame number '" + std::string(fields[0].substr(0, 30)) + "' is not a number");
    if (!parse_number(fields[1], time) || !std::isfinite(time))
      return fail(ErrorCode::kMalformedFile, line.number,
                  "time '" + std::string(fields[1].substr(0, 30)) + "' is not a number");
    times.push_back(time);
    for (std::size_t m = 0; m < markers; ++m) {
      double xyz[3] = {0, 0, 0};
      bool ok = true;
      for (int k = 0; k < 3; ++k) {
        const std::string_view field = fields[2 + 3 * m + k];
        if (is_missing(field)) {
          ok = false;
          continue;
        }
        if (!parse_number(field, xyz[k]))
          return fail(ErrorCode::kMalformedFile, line.number,
                      "'" + std::string(field.substr(0, 30)) + "' is not a number (marker " + labels[m] +
                          " " + static_cast<char>('X' + k) + ", column " + std::to_string(3 + 3 * m + k) +
                          ")");
        if (!std::isfinite(xyz[k])) {
          ok = false;
          ++non_finite;
        }
      }
      if (ok) {
        Eigen::Map<Eigen::Vector3d> p(xyz);
        p = to_z_up * p * unit;
      } else {
        xyz[0] = xyz[1] = xyz[2] = 0;
      }
      for (double v : xyz) data.push_back(static_cast<float>(v));
      valid.push_back(ok ? 1 : 0);
    }
  }
  const std::size_t frames = times.size();
  if (frames == 0) return make_error(ErrorCode::kEmptyInput, "TRC: no frames after the header (line 5)");

  double declared_frames = 0;
  if (header_number("numframes", declared_frames) && declared_frames != static_cast<double>(frames))
    warnings.push_back("TRC line 3: NumFrames is " + std::to_string(static_cast<long long>(declared_frames)) +
                       " but the file holds " + std::to_string(frames) + " frames; used the frames found");
  if (non_finite > 0)
    warnings.push_back("TRC: " + std::to_string(non_finite) + " coordinates were infinite; marked invalid");

  // Frame rate: DataRate, else CameraRate, else the Time column.
  double rate = 0;
  if (!(header_number("datarate", rate) && rate > 0)) {
    if (header_number("camerarate", rate) && rate > 0) {
      warnings.push_back("TRC line 3: DataRate is missing or not positive; used CameraRate");
    } else if (frames >= 2 && times.back() > times.front()) {
      rate = static_cast<double>(frames - 1) / (times.back() - times.front());
      warnings.push_back("TRC line 3: DataRate and CameraRate are missing; rate taken from the Time column");
    } else {
      return fail(ErrorCode::kMalformedFile, 3,
                  "DataRate is missing or not positive and no Time column gives it");
    }
  }
  take.fps = rate;

  const Eigen::Index nf = static_cast<Eigen::Index>(frames), nm = static_cast<Eigen::Index>(markers);
  take.positions = Eigen::Map<const MatrixRXf>(data.data(), nf, 3 * nm);
  take.valid = Eigen::Map<const ValidityRX>(valid.data(), nf, nm);
  take.labels = std::move(labels);
  return take;
}

}  // namespace keypose
