#include "core/io/read_magnetic_csv.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <string_view>
#include <utility>
#include <vector>

#include "core/body/magnetic_block_model.h"
#include "core/io/rotation_to_z_up.h"
#include "core/io/text.h"
#include "core/io/tokenize_lines.h"
#include "core/io/units.h"

namespace keypose {

namespace {

constexpr std::string_view kMagic = "# keypose-magnetic-csv";
// Plausibility bounds that keep the arithmetic finite: a marker within 5 m of its sensor, a T-pose height
// between 20 cm and 5 m.
constexpr double kMaxOffsetInches = 200;
constexpr double kMinHeightM = 0.2, kMaxHeightM = 5;
constexpr const char* kAxisSuffixes[6] = {"_x", "_y", "_z", "_rx", "_ry", "_rz"};

using Line = TextLine;

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      fields.push_back(trim(line.substr(start, i - start)));
      start = i + 1;
    }
  }
  return fields;
}

// File text quoted in a message: at most 40 characters.
std::string quoted(std::string_view s) {
  return "'" + std::string(s.substr(0, 40)) + "'";
}

bool is_missing(std::string_view field) {
  if (field.empty()) return true;
  const std::string s = to_lower(field);
  return s == "nan" || s == "-nan" || s == "+nan";
}

Error fail(ErrorCode code, int line, const std::string& message) {
  return make_error(code, "magnetic CSV line " + std::to_string(line) + ": " + message);
}
Error fail_at(int line, std::size_t column, const std::string& column_name, const std::string& message) {
  return make_error(ErrorCode::kMalformedFile, "magnetic CSV line " + std::to_string(line) + ", column " +
                                                   std::to_string(column + 1) + " (" + column_name +
                                                   "): " + message);
}

std::string_view without_bom(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text;
}

struct Header {
  std::map<std::string, std::pair<std::string, int>> keys;  // key → (value, line)
  std::map<int, std::pair<Eigen::Vector3d, int>> offsets;   // body marker → (offset in inches, line)
};

// A "# key: value" line (key lower-cased); comments without a colon are ignored.
Result<bool> read_header_line(const Line& line, Header& header, std::vector<std::string>& warnings) {
  std::string_view body = trim(trim(line.text).substr(1));
  const auto colon = body.find(':');
  if (colon == std::string_view::npos) return true;
  const std::string key = to_lower(trim(body.substr(0, colon)));
  const std::string_view value = trim(body.substr(colon + 1));
  if (key == "offset") {
    const std::vector<TokenLine> tokens = tokenize_lines(value);  // one line: the value has no line break
    const std::vector<std::string_view> parts =
        tokens.empty() ? std::vector<std::string_view>{} : tokens[0].tokens;
    if (parts.size() != 4)
      return fail(ErrorCode::kMalformedFile, line.number,
                  "an offset line gives a marker and x y z in inches, found " + quoted(value));
    const int marker = body_model().index_of(std::string(parts[0]));
    if (marker < 0)
      return fail(ErrorCode::kMalformedFile, line.number,
                  "offset for " + quoted(parts[0]) + ", which is not a body-model marker");
    Eigen::Vector3d offset;
    for (int k = 0; k < 3; ++k) {
      if (!parse_finite_double(parts[1 + k], offset[k]))
        return fail(ErrorCode::kMalformedFile, line.number,
                    "offset of " + std::string(parts[0]) + ": " + quoted(parts[1 + k]) + " is not a number");
      if (std::abs(offset[k]) > kMaxOffsetInches)
        return fail(ErrorCode::kMalformedFile, line.number,
                    "offset of " + std::string(parts[0]) + ": " + quoted(parts[1 + k]) +
                        " inches is further than a body reaches");
    }
    if (!header.offsets.emplace(marker, std::make_pair(offset, line.number)).second)
      return fail(ErrorCode::kMalformedFile, line.number, "a second offset for " + std::string(parts[0]));
    return true;
  }
  static const char* const kKnown[] = {"unit", "up", "fps", "tpose_height", "offsets_height", "subject"};
  if (std::find(std::begin(kKnown), std::end(kKnown), key) == std::end(kKnown)) {
    warnings.push_back("magnetic CSV line " + std::to_string(line.number) + ": unknown key " + quoted(key) +
                       " ignored");
    return true;
  }
  if (!header.keys.emplace(key, std::make_pair(std::string(value), line.number)).second)
    return fail(ErrorCode::kMalformedFile, line.number, "the key " + key + " is given twice");
  return true;
}

// A positive finite number key; `required` false → 0 when absent.
Result<double> positive_key(const Header& header, const std::string& key, bool required, int column_line) {
  const auto it = header.keys.find(key);
  if (it == header.keys.end()) {
    if (!required) return 0.0;
    return fail(ErrorCode::kMalformedFile, column_line, "the header has no '# " + key + ": ...' line");
  }
  double v = 0;
  if (!parse_finite_double(it->second.first, v) || !(v > 0))
    return fail(ErrorCode::kMalformedFile, it->second.second,
                key + " is " + quoted(it->second.first) + ", not a positive number");
  return v;
}

}  // namespace

bool looks_like_magnetic_csv(ByteView bytes) {
  std::string_view text = without_bom(bytes.data ? bytes.text() : std::string_view{});
  return trim(text).substr(0, kMagic.size()) == kMagic;
}

Result<Take> read_magnetic_csv(ByteView bytes) {
  const std::string_view text = without_bom(bytes.data ? bytes.text() : std::string_view{});
  if (trim(text).empty()) return make_error(ErrorCode::kEmptyInput, "magnetic CSV: the input is empty");
  const std::vector<Line> lines = split_lines(text);
  std::size_t li = 0;
  while (li < lines.size() && trim(lines[li].text).empty()) ++li;
  const std::string_view magic = trim(lines[li].text);
  if (magic.substr(0, kMagic.size()) != kMagic)
    return fail(ErrorCode::kUnsupportedFormat, lines[li].number,
                "not a magnetic-capture CSV (the first line is not '# keypose-magnetic-csv 1')");
  if (trim(magic.substr(kMagic.size())) != "1")
    return fail(ErrorCode::kUnsupportedFormat, lines[li].number,
                "version " + quoted(trim(magic.substr(kMagic.size()))) + " is not supported (only 1)");

  Take take;
  take.format = "magnetic-csv";
  Header header;
  for (++li; li < lines.size(); ++li) {
    const std::string_view t = trim(lines[li].text);
    if (t.empty()) continue;
    if (t.front() != '#') break;
    if (auto ok = read_header_line(lines[li], header, take.warnings); !ok) return ok.error();
  }
  if (li == lines.size())
    return make_error(ErrorCode::kEmptyInput,
                      "magnetic CSV: no column line (time, waist_x, ...) after the header");
  const Line& column_line = lines[li];

  // Keys.
  const auto unit_it = header.keys.find("unit");
  if (unit_it == header.keys.end())
    return fail(ErrorCode::kMalformedFile, column_line.number,
                "the header has no '# unit: ...' line (m, cm, mm or in)");
  const auto length_unit = find_length_unit(unit_it->second.first);
  const double unit = length_unit ? length_unit->metres : 0.0;
  if (!(unit > 0))
    return fail(ErrorCode::kMalformedFile, unit_it->second.second,
                "unit is " + quoted(unit_it->second.first) + ", not one of m, cm, mm, in");
  take.source_unit = to_lower(unit_it->second.first);
  char up = 'z';
  if (const auto it = header.keys.find("up"); it != header.keys.end()) {
    const std::string u = to_lower(it->second.first);
    if (u != "x" && u != "y" && u != "z")
      return fail(ErrorCode::kMalformedFile, it->second.second,
                  "up is " + quoted(it->second.first) + ", not x, y or z");
    up = u[0];
  }
  take.source_up_axis = up;
  auto tpose = positive_key(header, "tpose_height", true, column_line.number);
  if (!tpose) return tpose.error();
  auto fps_key = positive_key(header, "fps", false, column_line.number);
  if (!fps_key) return fps_key.error();
  auto offsets_height = positive_key(header, "offsets_height", false, column_line.number);
  if (!offsets_height) return offsets_height.error();
  if (const auto it = header.keys.find("subject"); it != header.keys.end()) take.subject = it->second.first;
  for (const auto& [key, value] :
       {std::pair<std::string, double>{"tpose_height", *tpose}, {"offsets_height", *offsets_height}}) {
    const auto it = header.keys.find(key);
    if (it == header.keys.end()) continue;
    if (!(value * unit >= kMinHeightM && value * unit <= kMaxHeightM))
      return fail(ErrorCode::kMalformedFile, it->second.second,
                  key + " is " + quoted(it->second.first) + " " + take.source_unit +
                      ", not a person's height (0.2 to 5 m)");
  }

  MagneticBlockModel model = table_block_model();
  if (!header.offsets.empty()) {
    std::string missing;
    for (int b = 0; b < kBodyMarkerCount; ++b) {
      const auto it = header.offsets.find(b);
      if (it == header.offsets.end())
        missing += (missing.empty() ? "" : " ") + body_model().markers[b].name;
      else
        model.offset_in[b] = it->second.first;
    }
    if (!missing.empty())
      return fail(ErrorCode::kMalformedFile, header.offsets.begin()->second.second,
                  "the file gives offsets for " + std::to_string(header.offsets.size()) +
                      " markers; give all 33 or none (missing: " + missing + ")");
    model.reference_height_m = (*offsets_height > 0 ? *offsets_height : *tpose) * unit;
  } else if (*offsets_height > 0) {
    take.warnings.push_back("magnetic CSV: offsets_height is given without offset lines; ignored");
  }

  // Columns: time and six per sensor, in any order.
  const auto names = split_commas(column_line.text);
  std::size_t time_column = names.size();
  std::vector<std::size_t> sensor_column(6 * kMagneticSensorCount, names.size());
  for (std::size_t c = 0; c < names.size(); ++c) {
    const std::string name = to_lower(names[c]);
    std::size_t* slot = nullptr;
    if (name == "time") {
      slot = &time_column;
    } else {
      for (int s = 0; s < kMagneticSensorCount && !slot; ++s)
        for (int k = 0; k < 6 && !slot; ++k)
          if (name == magnetic_sensor_names()[s] + kAxisSuffixes[k]) slot = &sensor_column[6 * s + k];
    }
    if (!slot)
      return fail_at(column_line.number, c, std::string(names[c].substr(0, 40)),
                     "unknown column (expected time and <sensor>_x _y _z _rx _ry _rz for the 11 sensors)");
    if (*slot != names.size())
      return fail_at(column_line.number, c, std::string(names[c].substr(0, 40)), "the column is named twice");
    *slot = c;
  }
  if (time_column == names.size())
    return fail(ErrorCode::kMalformedFile, column_line.number, "no 'time' column");
  for (int i = 0; i < 6 * kMagneticSensorCount; ++i)
    if (sensor_column[i] == names.size())
      return fail(ErrorCode::kMalformedFile, column_line.number,
                  "no '" + magnetic_sensor_names()[i / 6] + kAxisSuffixes[i % 6] + "' column");

  // Frames, in the file's unit and axes.
  std::vector<double> times, values;  // values: 6 per sensor per frame
  std::vector<std::uint8_t> present;  // 1 per sensor per frame
  for (++li; li < lines.size(); ++li) {
    const Line& line = lines[li];
    const std::string_view t = trim(line.text);
    if (t.empty() || t.front() == '#') continue;
    const auto fields = split_commas(line.text);
    if (fields.size() != names.size())
      return fail(
          ErrorCode::kMalformedFile, line.number,
          "expected " + std::to_string(names.size()) + " fields, found " + std::to_string(fields.size()));
    double time = 0;
    if (fields[time_column].empty()) return fail_at(line.number, time_column, "time", "the time is missing");
    if (!parse_finite_double(fields[time_column], time))
      return fail_at(line.number, time_column, "time",
                     quoted(fields[time_column]) + " is not a finite number");
    if (!times.empty() && !(time > times.back()))
      return fail_at(line.number, time_column, "time",
                     quoted(fields[time_column]) + " is not after the previous frame's time");
    times.push_back(time);
    for (int s = 0; s < kMagneticSensorCount; ++s) {
      bool ok = true;
      double v[6] = {0, 0, 0, 0, 0, 0};
      for (int k = 0; k < 6; ++k) {
        const std::size_t c = sensor_column[6 * s + k];
        if (is_missing(fields[c])) {
          ok = false;
        } else if (!parse_finite_double(fields[c], v[k])) {
          return fail_at(line.number, c, magnetic_sensor_names()[s] + kAxisSuffixes[k],
                         quoted(fields[c]) + " is not a finite number");
        }
      }
      values.insert(values.end(), v, v + 6);
      present.push_back(ok ? 1 : 0);
    }
  }
  const Eigen::Index frames = static_cast<Eigen::Index>(times.size());
  if (frames == 0)
    return make_error(ErrorCode::kEmptyInput, "magnetic CSV: no frames after the column line (line " +
                                                  std::to_string(column_line.number) + ")");
  if (std::find(present.begin(), present.end(), 1) == present.end())
    return make_error(ErrorCode::kEmptyInput,
                      "magnetic CSV: no sensor sample is present (every sensor has an empty or NaN field)");

  if (*fps_key > 0) {
    take.fps = *fps_key;
  } else if (frames >= 2) {
    take.fps = static_cast<double>(frames - 1) / (times.back() - times.front());
    take.warnings.push_back("magnetic CSV: no fps key; the rate is taken from the time column");
  } else {
    return fail(ErrorCode::kMalformedFile, column_line.number,
                "no '# fps: ...' line and a single frame: the frame rate is unknown");
  }
  if (!std::isfinite(take.fps))
    return fail(ErrorCode::kMalformedFile, column_line.number, "the time column gives no finite frame rate");

  // To metres and Z up: positions p → A·p·unit, frames R → A·R (the Euler angles re-expressed).
  const Eigen::Matrix3d a = rotation_to_z_up(up);
  SensorPoses poses;
  poses.positions = MatrixRX::Zero(frames, 3 * kMagneticSensorCount);
  poses.euler_deg = MatrixRX::Zero(frames, 3 * kMagneticSensorCount);
  poses.valid = Eigen::Map<const ValidityRX>(present.data(), frames, kMagneticSensorCount);
  for (Eigen::Index f = 0; f < frames; ++f) {
    for (int s = 0; s < kMagneticSensorCount; ++s) {
      const double* v = &values[(f * kMagneticSensorCount + s) * 6];
      poses.positions.block<1, 3>(f, 3 * s) = (a * Eigen::Vector3d(v[0], v[1], v[2]) * unit).transpose();
      const Eigen::Matrix3d r = rotation_from_euler_deg(v[3], v[4], v[5]);
      poses.euler_deg.block<1, 3>(f, 3 * s) =
          (up == 'z' ? Eigen::Vector3d(v[3], v[4], v[5]) : euler_deg_from_rotation(a * r)).transpose();
    }
  }
  MagneticMarkers markers = convert_sensors_to_markers(poses, model, *tpose * unit);
  take.positions = markers.positions.cast<float>();
  take.valid = std::move(markers.valid);
  for (const BodyMarker& m : body_model().markers) take.labels.push_back(m.name);
  return take;
}

}  // namespace keypose
