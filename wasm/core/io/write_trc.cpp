#include "core/io/write_trc.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/io/rotation_to_z_up.h"
#include "core/io/units.h"

namespace keypose {
namespace {

// Tabs and line breaks in a name would shift the columns.
std::string clean(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  return out;
}

std::string rate_text(double fps) {
  char buf[64];
  const bool two_decimals = std::abs(fps * 100 - std::round(fps * 100)) < 1e-6;
  std::snprintf(buf, sizeof buf, two_decimals ? "%.2f" : "%.6f", fps);
  return buf;
}

void append_number(std::string& out, double v, int decimals) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  if (n > 0) out.append(buf, std::min<size_t>(n, sizeof buf - 1));
}

}  // namespace

std::string write_trc(const Take& take, const TrcWriteOptions& options) {
  const int frames = take.frame_count();
  const int markers =
      static_cast<int>(std::min<Eigen::Index>(take.marker_count(), take.positions.cols() / 3));
  const int decimals = std::clamp(options.decimals, 0, 9);
  const bool has_valid = take.valid.rows() == frames && take.valid.cols() >= markers;
  std::string name = options.file_name;
  if (name.empty()) name = (take.subject.empty() ? std::string("take") : take.subject) + ".trc";
  const std::string rate = rate_text(take.fps);
  // Core Z up → TRC Y up (the inverse of the readers' rotation), metres → millimetres.
  const Eigen::Matrix3d from_z_up = rotation_to_z_up('y').transpose();
  const double per_metre = 1.0 / find_length_unit("mm")->metres;

  std::string out;
  out.reserve(static_cast<size_t>(frames) * (markers * 3 * (decimals + 8) + 24) + 4096);
  out += "PathFileType\t4\t(X/Y/Z)\t" + clean(name) + "\n";
  out +=
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n";
  out += rate + "\t" + rate + "\t" + std::to_string(frames) + "\t" + std::to_string(markers) + "\tmm\t" +
         rate + "\t1\t" + std::to_string(frames) + "\n";
  out += "Frame#\tTime";
  for (int m = 0; m < markers; ++m) out += "\t" + clean(take.labels[m]) + "\t\t";
  out += "\n\t";
  for (int m = 1; m <= markers; ++m) {
    const std::string k = std::to_string(m);
    out += "\tX" + k + "\tY" + k + "\tZ" + k;
  }
  out += "\n\n";

  for (int f = 0; f < frames; ++f) {
    out += std::to_string(f + 1);
    out += '\t';
    append_number(out, take.fps > 0 ? f / take.fps : 0.0, decimals);
    for (int m = 0; m < markers; ++m) {
      const double x = take.positions(f, 3 * m), y = take.positions(f, 3 * m + 1),
                   z = take.positions(f, 3 * m + 2);
      const bool ok =
          (!has_valid || take.valid(f, m)) && std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
      if (!ok) {
        out += "\t\t\t";
        continue;
      }
      const Eigen::Vector3d p = from_z_up * Eigen::Vector3d(x, y, z) * per_metre;
      for (int k = 0; k < 3; ++k) {
        out += '\t';
        append_number(out, p[k], decimals);
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace keypose
