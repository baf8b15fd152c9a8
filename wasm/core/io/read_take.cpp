#include "core/io/read_take.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <utility>

#include "core/io/read_asf_amc.h"
#include "core/io/read_bvh.h"
#include "core/io/read_c3d.h"
#include "core/io/read_magnetic_csv.h"
#include "core/io/read_skeleton_json.h"
#include "core/io/read_trc.h"
#include "core/io/text.h"

namespace keypose {

namespace {

std::string extension_of(const std::string& name) {
  const auto dot = name.find_last_of('.');
  if (dot == std::string::npos) return "";
  return to_lower(std::string_view(name).substr(dot + 1));
}

std::string stem_of(const std::string& name) {
  const auto slash = name.find_last_of("/\\");
  std::string base = slash == std::string::npos ? name : name.substr(slash + 1);
  const auto dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

bool starts_with_json_object(ByteView bytes) {
  for (std::size_t i = 0; i < bytes.size && i < 64; ++i) {
    if (std::isspace(bytes.data[i])) continue;
    return bytes.data[i] == '{';
  }
  return false;
}

// A dance video (WebM/Matroska by its EBML header, MP4/QuickTime by its 'ftyp' box, or by its extension):
// poses are estimated from video in the app (web/src/video), not here.
bool looks_like_video(ByteView bytes, const std::string& ext) {
  const bool ebml = bytes.size >= 4 && bytes.data[0] == 0x1A && bytes.data[1] == 0x45 &&
                    bytes.data[2] == 0xDF && bytes.data[3] == 0xA3;
  const bool ftyp = bytes.size >= 8 && std::memcmp(bytes.data + 4, "ftyp", 4) == 0;
  return ebml || ftyp || ext == "webm" || ext == "mp4" || ext == "mov" || ext == "m4v" || ext == "mkv" ||
         ext == "avi";
}

}  // namespace

MotionFormat detect_motion_format(ByteView bytes, const std::string& file_name) {
  if (looks_like_c3d(bytes)) return MotionFormat::kC3d;
  if (looks_like_bvh(bytes)) return MotionFormat::kBvh;
  if (looks_like_trc(bytes)) return MotionFormat::kTrc;
  if (looks_like_magnetic_csv(bytes)) return MotionFormat::kMagneticCsv;
  if (starts_with_json_object(bytes)) return MotionFormat::kSkeletonJson;
  // Content decides; the extension only when no reader recognises the bytes (a truncated file, say).
  static const std::pair<const char*, MotionFormat> kByExtension[] = {
      {"c3d", MotionFormat::kC3d},        {"bvh", MotionFormat::kBvh}, {"trc", MotionFormat::kTrc},
      {"amc", MotionFormat::kAmc},        {"asf", MotionFormat::kAsf}, {"json", MotionFormat::kSkeletonJson},
      {"csv", MotionFormat::kMagneticCsv}};
  const std::string ext = extension_of(file_name);
  for (const auto& [extension, format] : kByExtension)
    if (ext == extension) return format;
  return MotionFormat::kUnknown;
}

Result<Take> read_take(ByteView bytes, const std::string& file_name, ByteView companion) {
  if (bytes.size == 0) return make_error(ErrorCode::kEmptyInput, "the file is empty");
  if (looks_like_video(bytes, extension_of(file_name)))
    return make_error(ErrorCode::kUnsupportedFormat,
                      "a video: poses are estimated from video by the app (open it in Keypose Studio in the "
                      "browser); the take exported from there (TRC or JSON) opens here like any other");
  Result<Take> take = make_error(ErrorCode::kUnsupportedFormat, "");
  switch (detect_motion_format(bytes, file_name)) {
    case MotionFormat::kC3d:
      take = read_c3d(bytes);
      break;
    case MotionFormat::kTrc:
      take = read_trc(bytes);
      break;
    case MotionFormat::kBvh:
      take = read_bvh(bytes);
      break;
    case MotionFormat::kSkeletonJson:
      take = read_skeleton_json(bytes);
      break;
    case MotionFormat::kMagneticCsv:
      take = read_magnetic_csv(bytes);
      break;
    case MotionFormat::kAmc:
      if (companion.size == 0)
        return make_error(
            ErrorCode::kInvalidArgument,
            "an AMC file holds only motion: give its ASF skeleton with it (e.g. 05.asf for 05_02.amc)");
      take = read_asf_amc(companion, bytes);
      break;
    case MotionFormat::kAsf:
      return make_error(ErrorCode::kInvalidArgument,
                        "an ASF file holds only a skeleton: open it with its AMC motion");
    case MotionFormat::kUnknown:
      if (const std::string ext = extension_of(file_name); ext == "fbx" || ext == "glb" || ext == "gltf")
        return make_error(
            ErrorCode::kUnsupportedFormat,
            "FBX and glTF/GLB files are read by the Keypose Studio app (in the browser, through "
            "three.js); the command line reads C3D, TRC, BVH, ASF+AMC, JSON and CSV");
      return make_error(ErrorCode::kUnsupportedFormat,
                        "not a motion format Keypose Studio reads (C3D, TRC, BVH, ASF+AMC, skeleton JSON, "
                        "magnetic-capture CSV)");
  }
  if (take.ok() && take->subject.empty()) take->subject = stem_of(file_name);
  return take;
}

}  // namespace keypose
