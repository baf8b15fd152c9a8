// Sensor poses → the magnetic-capture CSV of docs/magnetic-csv.md (what read_magnetic_csv reads).
//
// Writes the "# keypose-magnetic-csv 1" line, the header keys (unit, up z, fps, tpose_height, subject, and
// with a block model its offsets_height and one "offset:" line per marker), the column line (time, then
// <sensor>_x _y _z _rx _ry _rz for the 11 sensors) and one line per frame. A sensor that is not valid in a
// frame is written as six empty fields.
#pragma once

#include <string>

#include "core/body/magnetic_block_model.h"

namespace keypose {

struct MagneticCsvWriteOptions {
  std::string unit = "in";                      // length unit of the positions: m, cm, mm or in
  double tpose_height_m = 0;                    // the performer's T-pose height (written in `unit`)
  std::string subject;                          // "" → no subject line
  const MagneticBlockModel* offsets = nullptr;  // written as offset lines when given
  int decimals = 6;                             // of positions (in `unit`), angles and time
};

// poses: #frames by 3·11 (metres, Z up) and their Euler angles; fps > 0.
std::string write_magnetic_csv(const SensorPoses& poses, double fps, const MagneticCsvWriteOptions& options);

}  // namespace keypose
