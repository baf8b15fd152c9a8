#include "core/io/write_magnetic_csv.h"

#include <algorithm>
#include <cassert>
#include <cstdio>

#include "core/io/read_magnetic_csv.h"
#include "core/io/units.h"

namespace keypose {

namespace {

void append_number(std::string& out, double v, int decimals) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  if (n > 0) out.append(buf, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buf - 1));
}

// Line breaks in a subject would end the header line early.
std::string one_line(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return out;
}

}  // namespace

std::string write_magnetic_csv(const SensorPoses& poses, double fps, const MagneticCsvWriteOptions& options) {
  const auto length_unit = find_length_unit(options.unit);
  const double unit = length_unit ? length_unit->metres : 0.0;
  assert(unit > 0 && fps > 0);
  const int decimals = std::clamp(options.decimals, 0, 12);
  const Eigen::Index frames = poses.positions.rows();
  std::string out = "# keypose-magnetic-csv 1\n# unit: " + options.unit + "\n# up: z\n# fps: ";
  append_number(out, fps, 6);
  out += "\n# tpose_height: ";
  append_number(out, options.tpose_height_m / unit, decimals);
  out += "\n";
  if (!options.subject.empty()) out += "# subject: " + one_line(options.subject) + "\n";
  if (options.offsets) {
    out += "# offsets_height: ";
    append_number(out, options.offsets->reference_height_m / unit, decimals);
    out += "\n";
    for (int b = 0; b < kBodyMarkerCount; ++b) {
      out += "# offset: " + body_model().markers[b].name;
      for (int k = 0; k < 3; ++k) {
        out += ' ';
        append_number(out, options.offsets->offset_in[b][k], decimals);
      }
      out += '\n';
    }
  }
  out += "time";
  for (const std::string& s : magnetic_sensor_names())
    out += "," + s + "_x," + s + "_y," + s + "_z," + s + "_rx," + s + "_ry," + s + "_rz";
  out += '\n';
  for (Eigen::Index f = 0; f < frames; ++f) {
    append_number(out, static_cast<double>(f) / fps, decimals);
    for (int s = 0; s < kMagneticSensorCount; ++s) {
      if (!poses.valid(f, s)) {
        out += ",,,,,,";
        continue;
      }
      for (int k = 0; k < 3; ++k) {
        out += ',';
        append_number(out, poses.positions(f, 3 * s + k) / unit, decimals);
      }
      for (int k = 0; k < 3; ++k) {
        out += ',';
        append_number(out, poses.euler_deg(f, 3 * s + k), decimals);
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace keypose
