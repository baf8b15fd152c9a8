// BodyMotion → a plain CSV of the 33 body-model markers (docs/cli.md, `keypose convert IN OUT.csv`).
//
// Layout: one header line "frame,time,LFHD_x,LFHD_y,LFHD_z,RFHD_x,..." (the markers in body-model order),
// then one line per frame: the frame index (from 0), the time (frame / fps, seconds) and x, y, z of each
// marker in metres, Z up (the core's frame). A value that is not finite is written as an empty field. Lines
// end with "\n".
#pragma once

#include <string>

#include "core/types.h"

namespace keypose {

struct CsvWriteOptions {
  int decimals = 6;  // of the positions (metres) and the time (0..9)
};

// motion.positions: #frames by 3·33.
std::string write_csv(const BodyMotion& motion, const CsvWriteOptions& options = {});

}  // namespace keypose
