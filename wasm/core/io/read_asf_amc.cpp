#include "core/io/read_asf_amc.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "core/io/rotation_to_z_up.h"
#include "core/io/text.h"
#include "core/io/tokenize_lines.h"
#include "core/io/units.h"

namespace keypose {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxValues = std::size_t{1} << 28;

enum class Dof { kRx, kRy, kRz, kTx, kTy, kTz, kL };

struct Bone {
  std::string name;
  int line = 0;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double length = 0;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // angles in the ASF angle unit
  std::string axis_order = "XYZ";
  std::vector<Dof> dofs;
  int parent = -1;  // -1: the root
  std::vector<int> children;
  int first_value = 0;  // index of its first value in a frame's value block
};

using Line = TokenLine;

Error asf_error(int line, const std::string& what) {
  return make_error(ErrorCode::kMalformedFile, "ASF line " + std::to_string(line) + ": " + what);
}
Error amc_error(int line, const std::string& what) {
  return make_error(ErrorCode::kMalformedFile, "AMC line " + std::to_string(line) + ": " + what);
}

std::optional<Dof> parse_dof(std::string_view token) {
  const std::string t = to_lower(token);
  if (t == "rx") return Dof::kRx;
  if (t == "ry") return Dof::kRy;
  if (t == "rz") return Dof::kRz;
  if (t == "tx") return Dof::kTx;
  if (t == "ty") return Dof::kTy;
  if (t == "tz") return Dof::kTz;
  if (t == "l") return Dof::kL;
  return std::nullopt;
}

const char* dof_name(Dof d) {
  static const char* kNames[] = {"rx", "ry", "rz", "tx", "ty", "tz", "l"};
  return kNames[static_cast<int>(d)];
}

// Rotation of angles (x, y, z) applied in `order` (first innermost), column vectors.
Eigen::Matrix3d ordered_rotation(const Eigen::Vector3d& angles_rad, const std::string& order) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (char c : order) {
    const int k = std::toupper(static_cast<unsigned char>(c)) - 'X';
    r = Eigen::AngleAxisd(angles_rad[k], Eigen::Vector3d::Unit(k)).toRotationMatrix() * r;
  }
  return r;
}

bool valid_order(std::string_view order) {
  if (order.size() != 3) return false;
  std::string o = to_lower(order);
  std::sort(o.begin(), o.end());
  return o == "xyz";
}

struct Asf {
  std::string name;
  double length_unit = 1.0;  // ":units length": lengths are in 1/length_unit inches
  bool degrees = true;
  std::vector<Dof> root_order;  // the AMC value order of the root
  std::string root_axis = "XYZ";
  Eigen::Vector3d root_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d root_orientation = Eigen::Vector3d::Zero();
  std::vector<Bone> bones;
  std::vector<int> root_children;
  std::vector<std::string> warnings;
};

std::optional<Error> read_vector(const Line& line, std::size_t from, Eigen::Vector3d& out, const char* what) {
  if (line.tokens.size() < from + 3) return asf_error(line.number, std::string(what) + " needs 3 numbers");
  for (int k = 0; k < 3; ++k)
    if (!parse_finite_double(line.tokens[from + k], out[k]))
      return asf_error(line.number, std::string(what) + ": '" + std::string(line.tokens[from + k]) +
                                        "' is not a finite number");
  return std::nullopt;
}

Result<Asf> parse_asf(std::string_view text) {
  const std::vector<Line> lines = tokenize_lines(text, '#');
  if (lines.empty()) return make_error(ErrorCode::kEmptyInput, "ASF: empty file");
  Asf asf;
  asf.root_order = {Dof::kTx, Dof::kTy, Dof::kTz, Dof::kRx, Dof::kRy, Dof::kRz};
  std::map<std::string, int> by_name;
  std::string section;
  bool saw_bonedata = false, saw_hierarchy = false;
  Bone* bone = nullptr;
  bool in_hierarchy_block = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Line& line = lines[i];
    const std::string_view first = line.tokens[0];
    if (first[0] == ':') {
      if (bone) return asf_error(line.number, "bone '" + bone->name + "' has no 'end'");
      section = to_lower(first);
      if (section == ":name" && line.tokens.size() > 1) asf.name = std::string(line.tokens[1]);
      if (section == ":bonedata") saw_bonedata = true;
      if (section == ":hierarchy") saw_hierarchy = true;
      continue;
    }
    const std::string key = to_lower(first);
    if (section == ":units") {
      if (line.tokens.size() < 2) return asf_error(line.number, ":units " + key + " needs a value");
      if (key == "length") {
        if (!parse_finite_double(line.tokens[1], asf.length_unit) || asf.length_unit <= 0)
          return asf_error(line.number, ":units length must be a positive number");
      } else if (key == "angle") {
        const std::string unit = to_lower(line.tokens[1]);
        if (unit != "deg" && unit != "rad")
          return asf_error(line.number, ":units angle must be deg or rad, not " + unit);
        asf.degrees = unit == "deg";
      }  // mass: not needed
    } else if (section == ":root") {
      if (key == "order") {
        asf.root_order.clear();
        for (std::size_t k = 1; k < line.tokens.size(); ++k) {
          auto d = parse_dof(line.tokens[k]);
          if (!d || *d == Dof::kL)
            return asf_error(line.number, "unknown root channel '" + std::string(line.tokens[k]) + "'");
          asf.root_order.push_back(*d);
        }
      } else if (key == "axis") {
        if (line.tokens.size() < 2 || !valid_order(line.tokens[1]))
          return asf_error(line.number, "root axis must be an order like XYZ");
        asf.root_axis = std::string(line.tokens[1]);
      } else if (key == "position") {
        if (auto e = read_vector(line, 1, asf.root_position, "root position")) return *e;
      } else if (key == "orientation") {
        if (auto e = read_vector(line, 1, asf.root_orientation, "root orientation")) return *e;
      } else {
        return asf_error(line.number, "unknown :root keyword '" + std::string(first) + "'");
      }
    } else if (section == ":bonedata") {
      if (key == "begin") {
        if (bone) return asf_error(line.number, "'begin' inside bone '" + bone->name + "'");
        asf.bones.emplace_back();
        bone = &asf.bones.back();
        bone->line = line.number;
      } else if (!bone) {
        return asf_error(line.number, "'" + std::string(first) + "' outside a begin/end block");
      } else if (key == "end") {
        if (bone->name.empty()) return asf_error(bone->line, "bone without a name");
        if (bone->name == "root" || by_name.count(bone->name))
          return asf_error(bone->line, "bone '" + bone->name + "' defined twice");
        by_name[bone->name] = static_cast<int>(asf.bones.size()) - 1;
        bone = nullptr;
      } else if (key == "name") {
        if (line.tokens.size() < 2) return asf_error(line.number, "name needs a value");
        bone->name = std::string(line.tokens[1]);
      } else if (key == "direction") {
        if (auto e = read_vector(line, 1, bone->direction, "direction")) return *e;
      } else if (key == "length") {
        if (line.tokens.size() < 2 || !parse_finite_double(line.tokens[1], bone->length) || bone->length < 0)
          return asf_error(line.number, "length must be a number of at least 0");
      } else if (key == "axis") {
        if (auto e = read_vector(line, 1, bone->axis, "axis")) return *e;
        if (line.tokens.size() > 4) {
          if (!valid_order(line.tokens[4]))
            return asf_error(line.number, "axis order must be like XYZ, not " + std::string(line.tokens[4]));
          bone->axis_order = std::string(line.tokens[4]);
        }
      } else if (key == "dof") {
        for (std::size_t k = 1; k < line.tokens.size(); ++k) {
          auto d = parse_dof(line.tokens[k]);
          if (!d) return asf_error(line.number, "unknown dof '" + std::string(line.tokens[k]) + "'");
          bone->dofs.push_back(*d);
        }
      } else if (key == "limits" || first[0] == '(' || key == "id" || key == "bodymass" || key == "cofmass") {
        // Limits (possibly continued on the following lines), ids and masses play no part in the positions.
      } else {
        return asf_error(line.number, "unknown bone keyword '" + std::string(first) + "'");
      }
    } else if (section == ":hierarchy") {
      if (key == "begin") {
        in_hierarchy_block = true;
        continue;
      }
      if (key == "end") {
        in_hierarchy_block = false;
        continue;
      }
      if (!in_hierarchy_block) return asf_error(line.number, "hierarchy line outside begin/end");
      int parent = -1;
      if (key != "root") {
        auto it = by_name.find(std::string(first));
        if (it == by_name.end())
          return asf_error(line.number,
                           "hierarchy names bone '" + std::string(first) + "' that :bonedata lacks");
        parent = it->second;
      }
      for (std::size_t k = 1; k < line.tokens.size(); ++k) {
        auto it = by_name.find(std::string(line.tokens[k]));
        if (it == by_name.end())
          return asf_error(line.number,
                           "hierarchy names bone '" + std::string(line.tokens[k]) + "' that :bonedata lacks");
        Bone& child = asf.bones[it->second];
        if (child.parent != -1 || std::find(asf.root_children.begin(), asf.root_children.end(), it->second) !=
                                      asf.root_children.end())
          return asf_error(line.number, "bone '" + child.name + "' has two parents");
        if (it->second == parent)
          return asf_error(line.number, "bone '" + child.name + "' is its own parent");
        child.parent = parent;
        (parent < 0 ? asf.root_children : asf.bones[parent].children).push_back(it->second);
      }
    }
    // :version, :documentation, :skin and unknown sections: ignored.
  }
  if (bone) return asf_error(bone->line, "bone '" + bone->name + "' has no 'end' (file truncated?)");
  if (!saw_bonedata) return make_error(ErrorCode::kMalformedFile, "ASF: no :bonedata section");
  if (!saw_hierarchy)
    return make_error(ErrorCode::kMalformedFile, "ASF: no :hierarchy section (file truncated?)");
  return asf;
}

}  // namespace

std::string asf_name_for_amc(const std::string& amc_file_name) {
  const std::size_t slash = amc_file_name.find_last_of("/\\");
  const std::size_t start = slash == std::string::npos ? 0 : slash + 1;
  std::string stem = amc_file_name.substr(start);
  const std::size_t dot = stem.find_last_of('.');
  if (dot != std::string::npos) stem = stem.substr(0, dot);
  const std::size_t underscore = stem.find('_');
  if (underscore != std::string::npos && underscore > 0) stem = stem.substr(0, underscore);
  return amc_file_name.substr(0, start) + stem + ".asf";
}

Result<Take> read_asf_amc(ByteView asf_bytes, ByteView amc_bytes, const AsfAmcOptions& options) {
  if (!(options.fps > 0) || !std::isfinite(options.fps))
    return make_error(ErrorCode::kInvalidArgument, "AMC: fps must be positive");
  if (asf_bytes.size == 0) return make_error(ErrorCode::kEmptyInput, "ASF: empty file");
  if (amc_bytes.size == 0) return make_error(ErrorCode::kEmptyInput, "AMC: empty file");
  auto parsed = parse_asf(asf_bytes.text());
  if (!parsed) return parsed.error();
  Asf& asf = *parsed;

  // Traversal order: parents before children; every bone must hang from the root.
  std::vector<int> order;
  std::vector<int> stack(asf.root_children.rbegin(), asf.root_children.rend());
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    order.push_back(b);
    for (auto it = asf.bones[b].children.rbegin(); it != asf.bones[b].children.rend(); ++it)
      stack.push_back(*it);
  }
  if (order.size() != asf.bones.size()) {
    for (const Bone& b : asf.bones)
      if (b.parent == -1 && std::find(asf.root_children.begin(), asf.root_children.end(),
                                      &b - asf.bones.data()) == asf.root_children.end())
        return asf_error(b.line, "bone '" + b.name + "' is not connected to the root in :hierarchy");
    return make_error(ErrorCode::kMalformedFile, "ASF: :hierarchy has a cycle");
  }
  std::map<std::string, int> by_name;
  int value_count = static_cast<int>(asf.root_order.size());
  for (std::size_t b = 0; b < asf.bones.size(); ++b) {
    by_name[asf.bones[b].name] = static_cast<int>(b);
    asf.bones[b].first_value = value_count;
    value_count += static_cast<int>(asf.bones[b].dofs.size());
  }

  // AMC frames.
  const std::vector<Line> lines = tokenize_lines(amc_bytes.text(), '#');
  bool degrees = asf.degrees;
  std::vector<double> values;      // #frames by value_count
  std::vector<std::uint8_t> seen;  // which bones the current frame gave
  int frames = 0, missing_bones = 0, last_number = 0;
  bool gaps = false;
  auto close_frame = [&]() {
    if (frames == 0) return;
    for (std::size_t b = 0; b < asf.bones.size(); ++b)
      missing_bones += !seen[b] && !asf.bones[b].dofs.empty();
    missing_bones += !seen[asf.bones.size()];
  };
  for (const Line& line : lines) {
    const std::string_view first = line.tokens[0];
    if (first[0] == ':') {
      const std::string key = to_lower(first);
      if (key == ":degrees") degrees = true;
      if (key == ":radians") degrees = false;
      continue;
    }
    double number = 0;
    if (line.tokens.size() == 1 && parse_finite_double(first, number)) {
      if (number != std::floor(number))
        return amc_error(line.number, "frame number '" + std::string(first) + "' is not whole");
      if (frames > 0 && number <= last_number)
        return amc_error(line.number, "frame number " + std::string(first) + " does not follow " +
                                          std::to_string(last_number));
      if (frames > 0 && number != last_number + 1) gaps = true;
      close_frame();
      if (static_cast<std::size_t>(frames + 1) * value_count > kMaxValues)
        return make_error(ErrorCode::kTooLarge, "AMC: too many frames");
      last_number = static_cast<int>(number);
      ++frames;
      values.resize(static_cast<std::size_t>(frames) * value_count, 0.0);
      seen.assign(asf.bones.size() + 1, 0);
      continue;
    }
    if (frames == 0)
      return amc_error(line.number, "'" + std::string(first) + "' before the first frame number");
    const std::string name(first);
    int bone = -1;
    std::size_t expected = asf.root_order.size();
    int offset = 0;
    if (name == "root") {
      bone = static_cast<int>(asf.bones.size());
    } else {
      auto it = by_name.find(name);
      if (it == by_name.end())
        return amc_error(line.number, "unknown bone '" + name + "' in frame " + std::to_string(last_number) +
                                          " (not in the ASF)");
      bone = it->second;
      expected = asf.bones[bone].dofs.size();
      offset = asf.bones[bone].first_value;
    }
    if (line.tokens.size() - 1 != expected) {
      std::string dofs;
      if (name == "root")
        for (Dof d : asf.root_order) dofs += std::string(dofs.empty() ? "" : " ") + dof_name(d);
      else
        for (Dof d : asf.bones[bone].dofs) dofs += std::string(dofs.empty() ? "" : " ") + dof_name(d);
      return amc_error(line.number, "bone '" + name + "' has " + std::to_string(expected) +
                                        " degrees of freedom (" + dofs + "), frame " +
                                        std::to_string(last_number) + " gives " +
                                        std::to_string(line.tokens.size() - 1) + " values");
    }
    if (seen[bone])
      return amc_error(line.number,
                       "bone '" + name + "' given twice in frame " + std::to_string(last_number));
    seen[bone] = 1;
    double* row = values.data() + static_cast<std::size_t>(frames - 1) * value_count + offset;
    for (std::size_t k = 0; k < expected; ++k)
      if (!parse_finite_double(line.tokens[k + 1], row[k]))
        return amc_error(line.number, "value " + std::to_string(k + 1) + " of bone '" + name + "' in frame " +
                                          std::to_string(last_number) + " is not a finite number ('" +
                                          std::string(line.tokens[k + 1]) + "')");
  }
  close_frame();
  if (frames == 0) return make_error(ErrorCode::kEmptyInput, "AMC: no frames");

  Take take;
  take.format = "amc";
  take.fps = options.fps;
  take.subject = asf.name;
  take.source_up_axis = 'y';
  char unit_name[32];
  std::snprintf(unit_name, sizeof unit_name, "in/%g", asf.length_unit);
  take.source_unit = unit_name;
  if (missing_bones > 0)
    take.warnings.push_back("AMC: " + std::to_string(missing_bones) +
                            " bone lines missing from frames; those bones keep zero angles");
  if (gaps) take.warnings.push_back("AMC: frame numbers are not consecutive; frames are taken in file order");
  take.fps_assumed = true;
  take.warnings.push_back("AMC: no frame rate in the file; " + number_text(options.fps) + " fps assumed");

  // Joints: root, every bone at its proximal end, then the tips of the leaf bones.
  std::vector<int> leaves;
  take.labels.push_back("root");
  take.parents.push_back(-1);
  for (const Bone& b : asf.bones) take.labels.push_back(b.name), take.parents.push_back(1 + b.parent);
  for (std::size_t b = 0; b < asf.bones.size(); ++b)
    if (asf.bones[b].children.empty()) {
      leaves.push_back(static_cast<int>(b));
      take.labels.push_back(asf.bones[b].name + "_end");
      take.parents.push_back(1 + static_cast<int>(b));
    }
  const Eigen::Index joints = static_cast<Eigen::Index>(take.labels.size());
  take.positions.resize(frames, 3 * joints);
  take.valid = ValidityRX::Ones(frames, joints);

  const double angle = degrees ? kPi / 180.0 : 1.0;
  const double asf_angle = asf.degrees ? kPi / 180.0 : 1.0;
  const double metres = find_length_unit("in")->metres / asf.length_unit;  // lengths are 1/length_unit inch
  const Eigen::Matrix3d to_z_up = rotation_to_z_up(take.source_up_axis);
  std::vector<Eigen::Matrix3d> c(asf.bones.size()), c_inverse(asf.bones.size());
  for (std::size_t b = 0; b < asf.bones.size(); ++b) {
    c[b] = ordered_rotation(asf.bones[b].axis * asf_angle, asf.bones[b].axis_order);
    c_inverse[b] = c[b].transpose();
    const double n = asf.bones[b].direction.norm();
    if (n > 0) asf.bones[b].direction /= n;  // unit direction: `length` carries the size
  }
  const Eigen::Matrix3d c_root = ordered_rotation(asf.root_orientation * asf_angle, asf.root_axis);

  std::vector<Eigen::Matrix3d> rotation(asf.bones.size());
  std::vector<Eigen::Vector3d> tip(asf.bones.size());
  auto store = [&](Eigen::Index frame, Eigen::Index joint, const Eigen::Vector3d& p) {
    take.positions.block<1, 3>(frame, 3 * joint) = (to_z_up * p * metres).transpose().cast<float>();
  };
  for (int f = 0; f < frames; ++f) {
    const double* row = values.data() + static_cast<std::size_t>(f) * value_count;
    Eigen::Vector3d root_position = asf.root_position, root_angles = Eigen::Vector3d::Zero();
    bool root_translated = false;
    for (std::size_t k = 0; k < asf.root_order.size(); ++k) {
      const Dof d = asf.root_order[k];
      if (d == Dof::kTx || d == Dof::kTy || d == Dof::kTz) {
        if (!root_translated) root_position.setZero();  // AMC translations are absolute
        root_translated = true;
        root_position[static_cast<int>(d) - static_cast<int>(Dof::kTx)] = row[k];
      } else {
        root_angles[static_cast<int>(d)] = row[k] * angle;
      }
    }
    const Eigen::Matrix3d root_rotation =
        c_root * ordered_rotation(root_angles, asf.root_axis) * c_root.transpose();
    store(f, 0, root_position);
    for (int b : order) {
      const Bone& bone = asf.bones[b];
      Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
      Eigen::Vector3d translation = Eigen::Vector3d::Zero();
      double length = bone.length;
      for (std::size_t k = 0; k < bone.dofs.size(); ++k) {
        const double v = row[bone.first_value + k];
        switch (bone.dofs[k]) {
          case Dof::kRx:
          case Dof::kRy:
          case Dof::kRz: {
            const int axis = static_cast<int>(bone.dofs[k]);
            m = Eigen::AngleAxisd(v * angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix() * m;
            break;
          }
          case Dof::kL:
            length += v;
            break;
          default:
            translation[static_cast<int>(bone.dofs[k]) - static_cast<int>(Dof::kTx)] = v;
            break;
        }
      }
      const Eigen::Matrix3d& parent_rotation = bone.parent < 0 ? root_rotation : rotation[bone.parent];
      const Eigen::Vector3d& start = bone.parent < 0 ? root_position : tip[bone.parent];
      rotation[b] = parent_rotation * c[b] * m * c_inverse[b];
      tip[b] = start + rotation[b] * (bone.direction * length + c[b] * translation);
      store(f, 1 + b, start);
    }
    for (std::size_t k = 0; k < leaves.size(); ++k)
      store(f, 1 + static_cast<Eigen::Index>(asf.bones.size() + k), tip[leaves[k]]);
  }
  return take;
}

}  // namespace keypose
