#include "core/io/read_skeleton_json.h"

#include <cmath>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/io/rotation_to_z_up.h"
#include "core/io/text.h"
#include "core/io/units.h"

namespace keypose {

namespace {

using nlohmann::json;

constexpr std::size_t kMaxValues = std::size_t{1} << 28;

// The member, or null when absent (operator[] on a const json must not be given a missing key).
const json& member(const json& object, const char* key) {
  static const json kNull;
  const auto it = object.find(key);
  return it == object.end() ? kNull : *it;
}

Error malformed(const std::string& what) {
  return make_error(ErrorCode::kMalformedFile, "skeleton JSON: " + what);
}

std::string where(const char* name, std::size_t i) {
  return std::string(name) + "[" + std::to_string(i) + "]";
}
std::string where(const char* name, std::size_t i, std::size_t j) {
  return where(name, i) + "[" + std::to_string(j) + "]";
}

// A finite number, or an error naming the place.
std::optional<Error> number_at(const json& v, const std::string& place, double& out) {
  if (!v.is_number()) return malformed(place + " is " + std::string(v.type_name()) + ", expected a number");
  out = v.get<double>();
  if (!std::isfinite(out)) return malformed(place + " is not a finite number");
  return std::nullopt;
}

void store_z_up(Take& take, Eigen::Index frame, Eigen::Index joint, const Eigen::Vector3d& p, double metres,
                const Eigen::Matrix3d& to_z_up) {
  take.positions.block<1, 3>(frame, 3 * joint) = (to_z_up * p * metres).transpose().cast<float>();
}

Result<Take> read_dance_layout(const json& doc, double fps) {
  const json& center = member(doc, "center");
  const json& skeletons = member(doc, "skeletons");
  if (!center.is_array())
    return malformed("center is " + std::string(center.type_name()) + ", expected an array");
  if (!skeletons.is_array())
    return malformed("skeletons is " + std::string(skeletons.type_name()) + ", expected an array");
  if (!(fps > 0))
    return make_error(ErrorCode::kInvalidArgument,
                      "skeleton JSON: no frame rate (fps_default must be positive)");
  const std::size_t n = skeletons.size();
  if (n == 0) return make_error(ErrorCode::kEmptyInput, "skeleton JSON: skeletons has no frames");
  if (center.size() != n)
    return malformed("center has " + std::to_string(center.size()) + " frames, skeletons " +
                     std::to_string(n));
  const std::vector<std::string>& names = dance_skeleton_joint_names();
  const std::size_t joints = names.size();
  if (n * 3 * joints > kMaxValues) return make_error(ErrorCode::kTooLarge, "skeleton JSON: too many frames");
  Take take;
  take.format = "skeleton-json";
  take.fps = fps;
  take.source_unit = "cm";
  take.source_up_axis = 'y';
  const double metres = find_length_unit(take.source_unit)->metres;
  const Eigen::Matrix3d to_z_up = rotation_to_z_up(take.source_up_axis);
  take.labels = names;
  take.positions.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(3 * joints));
  take.valid = ValidityRX::Ones(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(joints));
  for (std::size_t f = 0; f < n; ++f) {
    const json& c = center[f];
    if (!c.is_array() || c.size() != 3) return malformed(where("center", f) + " must be 3 numbers");
    Eigen::Vector3d origin;
    for (int k = 0; k < 3; ++k)
      if (auto e = number_at(c[k], where("center", f, k), origin[k])) return *e;
    const json& frame = skeletons[f];
    if (!frame.is_array() || frame.size() != joints)
      return malformed(where("skeletons", f) + " has " + std::to_string(frame.is_array() ? frame.size() : 0) +
                       " joints, expected " + std::to_string(joints));
    for (std::size_t j = 0; j < joints; ++j) {
      const json& p = frame[j];
      if (!p.is_array() || p.size() != 3)
        return malformed(where("skeletons", f, j) + " has " + std::to_string(p.is_array() ? p.size() : 0) +
                         " numbers, expected 3");
      Eigen::Vector3d v;
      for (int k = 0; k < 3; ++k)
        if (auto e = number_at(p[k], where("skeletons", f, j) + "[" + std::to_string(k) + "]", v[k]))
          return *e;
      store_z_up(take, static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(j), v + origin, metres,
                 to_z_up);
    }
  }
  const json& length = member(doc, "length");
  if (length.is_number() && length.get<double>() != static_cast<double>(n))
    take.warnings.push_back("skeleton JSON: length says " + std::to_string(length.get<double>()) +
                            " frames, skeletons has " + std::to_string(n));
  take.fps_assumed = true;
  take.warnings.push_back("skeleton JSON: no frame rate in the file; " + number_text(fps) + " fps assumed");
  return take;
}

Result<Take> read_keypose_layout(const json& doc, double fps_default) {
  Take take;
  take.format = "keypose-joints";
  // fps
  if (doc.contains("fps")) {
    if (auto e = number_at(member(doc, "fps"), "fps", take.fps)) return *e;
    if (take.fps <= 0) return malformed("fps must be positive");
  } else if (fps_default > 0) {
    take.fps = fps_default;
    take.fps_assumed = true;
    take.warnings.push_back("keypose-joints: no fps; " + number_text(fps_default) + " fps assumed");
  } else {
    return make_error(ErrorCode::kInvalidArgument, "keypose-joints: no fps in the file and no default");
  }
  // unit and up axis
  double metres = 1.0;
  take.source_unit = "m";
  if (doc.contains("unit")) {
    const json& unit = member(doc, "unit");
    const std::string u = unit.is_string() ? unit.get<std::string>() : "";
    const auto length_unit = find_length_unit(u);
    if (!length_unit) return malformed("unit must be \"m\", \"cm\", \"mm\" or \"in\"");
    metres = length_unit->metres;
    take.source_unit = std::string(length_unit->name);
  }
  take.source_up_axis = 'z';
  if (doc.contains("up")) {
    const json& up = member(doc, "up");
    const std::string u = up.is_string() ? up.get<std::string>() : "";
    if (u != "y" && u != "z") return malformed("up must be \"y\" or \"z\"");
    take.source_up_axis = u[0];
  }
  const Eigen::Matrix3d to_z_up = rotation_to_z_up(take.source_up_axis);
  if (doc.contains("subject") && member(doc, "subject").is_string())
    take.subject = member(doc, "subject").get<std::string>();
  // names
  const json& names = member(doc, "names");
  if (!names.is_array()) return malformed("names must be an array of strings");
  if (names.empty()) return make_error(ErrorCode::kEmptyInput, "keypose-joints: names is empty");
  for (std::size_t j = 0; j < names.size(); ++j) {
    if (!names[j].is_string())
      return malformed(where("names", j) + " is " + std::string(names[j].type_name()) +
                       ", expected a string");
    take.labels.push_back(names[j].get<std::string>());
  }
  // parents (optional): the hierarchy, for the joint mapper
  if (doc.contains("parents")) {
    const json& parents = member(doc, "parents");
    if (!parents.is_array() || parents.size() != take.labels.size())
      return malformed("parents must be an array of one joint index (or -1) per name");
    for (std::size_t j = 0; j < parents.size(); ++j) {
      const int p = parents[j].is_number_integer() ? parents[j].get<int>() : -2;
      if (p < -1 || p >= static_cast<int>(parents.size()) || p == static_cast<int>(j))
        return malformed(where("parents", j) + " is not -1 or another joint's index");
      take.parents.push_back(p);
    }
  }
  // frames
  const json& frames = member(doc, "frames");
  if (!frames.is_array()) return malformed("frames must be an array of arrays");
  const std::size_t n = frames.size(), joints = take.labels.size();
  if (n == 0) return make_error(ErrorCode::kEmptyInput, "keypose-joints: frames is empty");
  if (n * 3 * joints > kMaxValues) return make_error(ErrorCode::kTooLarge, "keypose-joints: too many frames");
  take.positions = MatrixRXf::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(3 * joints));
  take.valid = ValidityRX::Ones(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(joints));
  std::size_t invalid = 0;
  for (std::size_t f = 0; f < n; ++f) {
    const json& frame = frames[f];
    if (!frame.is_array() || frame.size() != 3 * joints)
      return malformed(where("frames", f) + " has " + std::to_string(frame.is_array() ? frame.size() : 0) +
                       " values, expected " + std::to_string(3 * joints) + " (3 per name)");
    for (std::size_t j = 0; j < joints; ++j) {
      Eigen::Vector3d v;
      bool missing = false;
      for (int k = 0; k < 3; ++k) {
        const json& x = frame[3 * j + k];
        if (x.is_null()) {
          missing = true;
          continue;
        }
        if (auto e = number_at(x, where("frames", f, 3 * j + k), v[k])) return *e;
      }
      if (missing) {
        take.valid(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(j)) = 0;
        ++invalid;
      } else {
        store_z_up(take, static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(j), v, metres, to_z_up);
      }
    }
  }
  if (invalid > 0)
    take.warnings.push_back("keypose-joints: " + std::to_string(invalid) +
                            " joint samples are null (invalid)");
  return take;
}

}  // namespace

const std::vector<std::string>& dance_skeleton_joint_names() {
  static const std::vector<std::string> kNames = {
      "head_right",    "head_left",  "spine",      "right_shoulder",  "right_elbow",     "right_wrist",
      "right_hand",    "right_hip",  "right_knee", "right_ankle",     "right_heel",      "right_toe",
      "left_shoulder", "left_elbow", "left_wrist", "left_hand",       "left_hip",        "left_knee",
      "left_ankle",    "left_heel",  "left_toe",   "left_hand_extra", "right_hand_extra"};
  return kNames;
}

Result<Take> read_skeleton_json(ByteView bytes, double fps_default) {
  if (bytes.size == 0) return make_error(ErrorCode::kEmptyInput, "skeleton JSON: empty file");
  const std::string_view text = bytes.text();
  const json doc = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return malformed("not valid JSON");
  if (!doc.is_object())
    return make_error(ErrorCode::kUnsupportedFormat, "skeleton JSON: the document is not an object");
  if (doc.contains("format")) {
    const json& format = member(doc, "format");
    if (!format.is_string() || format.get<std::string>() != "keypose-joints")
      return make_error(ErrorCode::kUnsupportedFormat,
                        "skeleton JSON: unknown format (expected \"keypose-joints\")");
    return read_keypose_layout(doc, fps_default);
  }
  if (doc.contains("skeletons") && doc.contains("center")) return read_dance_layout(doc, fps_default);
  return make_error(
      ErrorCode::kUnsupportedFormat,
      "skeleton JSON: neither {\"format\": \"keypose-joints\", ...} nor {length, center, skeletons}");
}

}  // namespace keypose
