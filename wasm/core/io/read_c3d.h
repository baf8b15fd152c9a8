// C3D reader: the 3D points of a C3D file (c3d.org specification) as a Take.
//
// Handles the three processor formats (Intel 84, DEC/VAX 85, SGI/MIPS big-endian 86), integer and float
// data, residuals (a negative residual marks an invalid sample), LABELS/LABELS2/..., 16-bit frame-count
// overflow (TRIAL:ACTUAL_START/END_FIELD, POINT:LONG_FRAMES, header), analog samples interleaved with the
// points (skipped), and the known writer bugs of the conformance set (POINT:DATA_START = 0, a parameter
// without its description-length byte). Analog data, events and force plates are not returned.
#pragma once

#include "core/io/bytes.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

// Returns a Take with
//   positions: #frames by 3·#markers, metres, Z up (rotated from the file's POINT:Y_SCREEN up axis)
//   valid:     #frames by #markers, 1 where the residual is not negative (invalid samples hold 0, never NaN)
//   labels:    POINT:LABELS (+ LABELS2, ...) trimmed of padding; subject: the shared "name:" prefix of the
//              labels, else SUBJECTS:NAMES when there is one subject
//   source_unit / source_up_axis: POINT:UNITS and the up axis before conversion; format "c3d".
// Errors: kUnsupportedFormat (not a C3D: byte 2 is not 0x50), kMalformedFile (inconsistent or truncated
// sections; the message starts "C3D: " and names the section or parameter), kEmptyInput (no points or
// frames). Recoverable problems (disagreeing counts, a repaired DATA_START, a truncated data section) go to
// warnings. Truncation rule: when the data section holds fewer frames than declared, the complete frames
// are read with a warning if they are at least half of the declared count; fewer than half (or none) means
// the counts themselves are wrong (reading would give garbage): kMalformedFile. Nothing is allocated
// beyond what the data section holds.
Result<Take> read_c3d(ByteView bytes);

// Cheap content check for format detection: a 512-byte header whose second byte is the C3D key 0x50.
bool looks_like_c3d(ByteView bytes);

}  // namespace keypose
