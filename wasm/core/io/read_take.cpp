#include "core/io/read_take.h"

#include <algorithm>
#include <cctype>

#include "core/io/read_asf_amc.h"
#include "core/io/read_bvh.h"
#include "core/io/read_c3d.h"
#include "core/io/read_magnetic_csv.h"
#include "core/io/read_skeleton_json.h"
#include "core/io/read_trc.h"

namespace keypose {

namespace {

std::string extension_of(const std::string& name) {
  const auto dot = name.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string ext = name.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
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

}  // namespace

MotionFormat detect_motion_format(ByteView bytes, const std::string& file_name) {
  if (looks_like_c3d(bytes)) return MotionFormat::kC3d;
  if (looks_like_bvh(bytes)) return MotionFormat::kBvh;
  if (looks_like_trc(bytes)) return MotionFormat::kTrc;
  if (looks_like_magnetic_csv(bytes)) return MotionFormat::kMagneticCsv;
  if (starts_with_json_object(bytes)) return MotionFormat::kSkeletonJson;
  const std::string ext = extension_of(file_name);
  if (ext == "c3d") return MotionFormat::kC3d;
  if (ext == "bvh") return MotionFormat::kBvh;
  if (ext == "trc") return MotionFormat::kTrc;
  if (ext == "amc") return MotionFormat::kAmc;
  if (ext == "asf") return MotionFormat::kAsf;
  if (ext == "json") return MotionFormat::kSkeletonJson;
  if (ext == "csv") return MotionFormat::kMagneticCsv;
  return MotionFormat::kUnknown;
}

Result<Take> read_take(ByteView bytes, const std::string& file_name, ByteView companion) {
  if (bytes.size == 0) return make_error(ErrorCode::kEmptyInput, "the file is empty");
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
