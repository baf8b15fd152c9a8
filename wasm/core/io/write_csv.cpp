#include "core/io/write_csv.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

#include "core/body/body_model.h"

namespace keypose {

namespace {

void append_number(std::string& out, double v, int decimals) {
  if (!std::isfinite(v)) return;  // an empty field
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  if (n > 0) out.append(buf, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buf - 1));
}

}  // namespace

std::string write_csv(const BodyMotion& motion, const CsvWriteOptions& options) {
  assert(motion.positions.cols() == 3 * kBodyMarkerCount);
  const int decimals = std::clamp(options.decimals, 0, 9);
  const Eigen::Index frames = motion.positions.rows();
  std::string out;
  out.reserve(static_cast<std::size_t>(frames) * (3 * kBodyMarkerCount * (decimals + 5) + 24) + 1024);
  out += "frame,time";
  for (const BodyMarker& m : body_model().markers)
    out += "," + m.name + "_x," + m.name + "_y," + m.name + "_z";
  out += '\n';
  for (Eigen::Index f = 0; f < frames; ++f) {
    out += std::to_string(f);
    out += ',';
    append_number(out, motion.fps > 0 ? static_cast<double>(f) / motion.fps : 0.0, decimals);
    for (Eigen::Index c = 0; c < motion.positions.cols(); ++c) {
      out += ',';
      append_number(out, motion.positions(f, c), decimals);
    }
    out += '\n';
  }
  return out;
}

}  // namespace keypose
