// TRC reader: Motion Analysis / OpenSim marker trajectories (tab-separated text) as a Take.
//
// Layout: "PathFileType" line, a line of header names (DataRate CameraRate NumFrames NumMarkers Units
// OrigDataRate OrigDataStartFrame OrigNumFrames) and one of their values, the marker-name row, the X1 Y1 Z1
// row, then one row per frame: Frame# Time x y z ... An empty field or NaN is a missing value.
#pragma once

#include "core/io/bytes.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

struct TrcOptions {
  // TRC files do not record their up axis; OpenSim and most exporters write Y up. A header column named
  // "UpAxis" (values X, Y or Z) overrides this.
  char up_axis = 'y';
};

// Returns a Take with
//   positions: #frames by 3·#markers, metres, Z up. From Y up the rotation is +90° about X:
//              (x, y, z)_zup = (x, -z, y), a proper rotation (det +1) that keeps X and sends +Y to +Z.
//              From X up: -90° about Y, (x, y, z)_zup = (-z, y, x); from Z up: unchanged.
//   valid:     #frames by #markers, 0 where any coordinate is empty or NaN (position then 0)
//   fps: DataRate (else CameraRate, else from the Time column); labels: the marker-name row, trimmed;
//   source_unit: Units; source_up_axis: options.up_axis; format "trc"; subject empty (the file name is not
//   known).
// Errors: kUnsupportedFormat (no "PathFileType" first line), kMalformedFile ("TRC line 7: expected 123
// values, found 120", bad numbers, a missing header), kEmptyInput (empty input, no markers, no frames).
Result<Take> read_trc(ByteView bytes, const TrcOptions& options);
Result<Take> read_trc(ByteView bytes);

// Cheap content check for format detection: the text starts with "PathFileType".
bool looks_like_trc(ByteView bytes);

}  // namespace keypose
