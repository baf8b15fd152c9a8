// Any motion file → Take: picks the reader by content (magic bytes, first keyword), else by the file name.
#pragma once

#include <string>

#include "core/io/bytes.h"
#include "core/result.h"
#include "core/types.h"

namespace keypose {

enum class MotionFormat { kUnknown, kC3d, kTrc, kBvh, kAmc, kAsf, kSkeletonJson, kMagneticCsv };

// The format of a file from its first bytes, falling back on the extension of file_name (a .csv without the
// magnetic-capture magic line is still given to that reader, whose error then says what a CSV must hold).
MotionFormat detect_motion_format(ByteView bytes, const std::string& file_name);

// bytes: the file; file_name: its name (for the extension and the take's subject when the file names none);
// companion: the ASF skeleton when bytes is an AMC motion (empty otherwise).
// Errors: kUnsupportedFormat naming what is read; the reader's own error otherwise.
Result<Take> read_take(ByteView bytes, const std::string& file_name, ByteView companion = {});

}  // namespace keypose
