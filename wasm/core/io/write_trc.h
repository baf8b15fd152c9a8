// Take → OpenSim-style TRC text (tab-separated, in millimetres, Y up as the TRC convention has it).
//
// Axis mapping: core (x, y, z), Z up, Y front  →  TRC (X, Y, Z) = (x, z, -y), Y up (a right-handed rotation
// of -90° about X). read_trc applies the inverse, TRC (X, Y, Z) → core (X, -Z, Y), so write then read gives
// the take back (to the printed precision).
//
// Layout: PathFileType line, the DataRate... header and its values (DataRate = CameraRate = OrigDataRate =
// fps, NumFrames, NumMarkers, Units "mm", OrigDataStartFrame 1), the Frame#/Time/marker-name line (each name
// followed by two empty columns), the X1 Y1 Z1 ... line, an empty line, then one line per frame: frame number
// (from 1), time (frame / fps, s), x y z per marker. Samples that are not valid (or not finite) are written
// as empty fields.
#pragma once

#include <string>

#include "core/types.h"

namespace keypose {

struct TrcWriteOptions {
  std::string file_name;  // for the PathFileType line; "" → the subject (or "take") + ".trc"
  int decimals = 5;       // of the millimetre values and the time (0..9)
};

std::string write_trc(const Take& take, const TrcWriteOptions& options = {});

}  // namespace keypose
