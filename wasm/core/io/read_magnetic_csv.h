// Magnetic-capture CSV (docs/magnetic-csv.md) → Take of the 33 body-model markers, through the block model of
// the method's appendix B (core/body/magnetic_block_model.h).
//
// Layout: line 1 "# keypose-magnetic-csv 1"; then "# key: value" lines (unit, tpose_height required; up, fps,
// subject, offsets_height and "offset: MARKER x y z" optional); then the column line naming time and, for
// each of the 11 sensors, <sensor>_x _y _z (positions in `unit`) and <sensor>_rx _ry _rz (Euler angles α, β,
// γ in degrees, R = Rz·Ry·Rx), in any order; then one comma-separated line per frame. An empty field or NaN
// in a sensor's columns marks that sensor missing in that frame (its markers are then not valid).
#pragma once

#include "core/io/bytes.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

// Returns a Take with
//   positions: #frames by 3·33 in body-model order, metres, Z up; labels: the body model's marker names;
//   valid: #frames by 33; fps: the fps key, else from the time column; format "magnetic-csv";
//   source_unit: unit; source_up_axis: up (default z); subject: the subject key (may be empty).
// The markers are placed with the file's offsets when it gives them (all 33 or none; measured at
// offsets_height, default tpose_height), else with Tables C.4–C.5 (measured at the table model's reference
// height), scaled by tpose_height / offsets_height.
// Errors (messages start "magnetic CSV line L" and name the column where one is at fault):
//   kUnsupportedFormat: no magic line, another version;
//   kMalformedFile: missing or bad keys, a height outside 0.2–5 m, an offset over 200 in, some but not all 33
//     offsets, unknown, duplicate or missing columns, a line with the wrong number of fields, a field that is
//     not a finite number, the time missing or not increasing;
//   kEmptyInput: empty input, no frames, no sensor sample present.
Result<Take> read_magnetic_csv(ByteView bytes);

// Cheap content check for format detection: the first line is the magic line.
bool looks_like_magnetic_csv(ByteView bytes);

}  // namespace keypose
