// The ASF skeleton, read section by section: :units, :root, :bonedata (begin/end blocks) and :hierarchy; the
// other sections (:version, :name's value aside, :documentation, :skin, unknown ones) are skipped.
#include <algorithm>

#include "core/io/asf_amc_sections.h"
#include "core/io/text.h"
#include "core/io/tokenize_lines.h"

namespace keypose::asf_amc {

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

namespace {

bool valid_order(std::string_view order) {
  if (order.size() != 3) return false;
  std::string o = to_lower(order);
  std::sort(o.begin(), o.end());
  return o == "xyz";
}

std::optional<Error> read_vector(const TokenLine& line, std::size_t from, Eigen::Vector3d& out,
                                 const char* what) {
  if (line.tokens.size() < from + 3) return asf_error(line.number, std::string(what) + " needs 3 numbers");
  for (int k = 0; k < 3; ++k)
    if (!parse_finite_double(line.tokens[from + k], out[k]))
      return asf_error(line.number, std::string(what) + ": '" + std::string(line.tokens[from + k]) +
                                        "' is not a finite number");
  return std::nullopt;
}

// One line of each section, given its keyword in lower case; the skeleton grows as they are read.
class AsfReader {
 public:
  AsfReader() { asf_.root_order = {Dof::kTx, Dof::kTy, Dof::kTz, Dof::kRx, Dof::kRy, Dof::kRz}; }

  std::optional<Error> line(const TokenLine& line);
  Result<Skeleton> finish();

 private:
  std::optional<Error> units(const TokenLine& line, const std::string& key);
  std::optional<Error> root(const TokenLine& line, const std::string& key);
  std::optional<Error> bonedata(const TokenLine& line, const std::string& key);
  std::optional<Error> bone_keyword(const TokenLine& line, const std::string& key);
  std::optional<Error> hierarchy(const TokenLine& line, const std::string& key);
  Bone* open_bone() { return open_bone_ < 0 ? nullptr : &asf_.bones[open_bone_]; }

  Skeleton asf_;
  std::string section_;
  bool saw_bonedata_ = false, saw_hierarchy_ = false;
  int open_bone_ = -1;  // the bone between begin and end
  bool in_hierarchy_block_ = false;
};

std::optional<Error> AsfReader::line(const TokenLine& line) {
  const std::string_view first = line.tokens[0];
  if (first[0] == ':') {
    if (const Bone* bone = open_bone())
      return asf_error(line.number, "bone '" + bone->name + "' has no 'end'");
    section_ = to_lower(first);
    if (section_ == ":name" && line.tokens.size() > 1) asf_.name = std::string(line.tokens[1]);
    if (section_ == ":bonedata") saw_bonedata_ = true;
    if (section_ == ":hierarchy") saw_hierarchy_ = true;
    return std::nullopt;
  }
  const std::string key = to_lower(first);
  if (section_ == ":units") return units(line, key);
  if (section_ == ":root") return root(line, key);
  if (section_ == ":bonedata") return bonedata(line, key);
  if (section_ == ":hierarchy") return hierarchy(line, key);
  return std::nullopt;  // :version, :documentation, :skin and unknown sections
}

std::optional<Error> AsfReader::units(const TokenLine& line, const std::string& key) {
  if (line.tokens.size() < 2) return asf_error(line.number, ":units " + key + " needs a value");
  if (key == "length") {
    if (!parse_finite_double(line.tokens[1], asf_.length_unit) || asf_.length_unit <= 0)
      return asf_error(line.number, ":units length must be a positive number");
  } else if (key == "angle") {
    const std::string unit = to_lower(line.tokens[1]);
    if (unit != "deg" && unit != "rad")
      return asf_error(line.number, ":units angle must be deg or rad, not " + unit);
    asf_.degrees = unit == "deg";
  }  // mass: not needed
  return std::nullopt;
}

std::optional<Error> AsfReader::root(const TokenLine& line, const std::string& key) {
  if (key == "order") {
    asf_.root_order.clear();
    for (std::size_t k = 1; k < line.tokens.size(); ++k) {
      auto d = parse_dof(line.tokens[k]);
      if (!d || *d == Dof::kL)
        return asf_error(line.number, "unknown root channel '" + std::string(line.tokens[k]) + "'");
      asf_.root_order.push_back(*d);
    }
  } else if (key == "axis") {
    if (line.tokens.size() < 2 || !valid_order(line.tokens[1]))
      return asf_error(line.number, "root axis must be an order like XYZ");
    asf_.root_axis = std::string(line.tokens[1]);
  } else if (key == "position") {
    return read_vector(line, 1, asf_.root_position, "root position");
  } else if (key == "orientation") {
    return read_vector(line, 1, asf_.root_orientation, "root orientation");
  } else {
    return asf_error(line.number, "unknown :root keyword '" + std::string(line.tokens[0]) + "'");
  }
  return std::nullopt;
}

std::optional<Error> AsfReader::bonedata(const TokenLine& line, const std::string& key) {
  if (key == "begin") {
    if (const Bone* bone = open_bone())
      return asf_error(line.number, "'begin' inside bone '" + bone->name + "'");
    asf_.bones.emplace_back();
    open_bone_ = static_cast<int>(asf_.bones.size()) - 1;
    asf_.bones.back().line = line.number;
    return std::nullopt;
  }
  Bone* bone = open_bone();
  if (!bone) return asf_error(line.number, "'" + std::string(line.tokens[0]) + "' outside a begin/end block");
  if (key == "end") {
    if (bone->name.empty()) return asf_error(bone->line, "bone without a name");
    if (bone->name == "root" || asf_.by_name.count(bone->name))
      return asf_error(bone->line, "bone '" + bone->name + "' defined twice");
    asf_.by_name[bone->name] = open_bone_;
    open_bone_ = -1;
    return std::nullopt;
  }
  return bone_keyword(line, key);
}

// A keyword inside a bone's begin/end block.
std::optional<Error> AsfReader::bone_keyword(const TokenLine& line, const std::string& key) {
  Bone& bone = *open_bone();
  const std::string_view first = line.tokens[0];
  if (key == "name") {
    if (line.tokens.size() < 2) return asf_error(line.number, "name needs a value");
    bone.name = std::string(line.tokens[1]);
  } else if (key == "direction") {
    return read_vector(line, 1, bone.direction, "direction");
  } else if (key == "length") {
    if (line.tokens.size() < 2 || !parse_finite_double(line.tokens[1], bone.length) || bone.length < 0)
      return asf_error(line.number, "length must be a number of at least 0");
  } else if (key == "axis") {
    if (auto e = read_vector(line, 1, bone.axis, "axis")) return e;
    if (line.tokens.size() > 4) {
      if (!valid_order(line.tokens[4]))
        return asf_error(line.number, "axis order must be like XYZ, not " + std::string(line.tokens[4]));
      bone.axis_order = std::string(line.tokens[4]);
    }
  } else if (key == "dof") {
    for (std::size_t k = 1; k < line.tokens.size(); ++k) {
      auto d = parse_dof(line.tokens[k]);
      if (!d) return asf_error(line.number, "unknown dof '" + std::string(line.tokens[k]) + "'");
      bone.dofs.push_back(*d);
    }
  } else if (key == "limits" || first[0] == '(' || key == "id" || key == "bodymass" || key == "cofmass") {
    // Limits (possibly continued on the following lines), ids and masses play no part in the positions.
  } else {
    return asf_error(line.number, "unknown bone keyword '" + std::string(first) + "'");
  }
  return std::nullopt;
}

// "parent child ..." between begin and end; "root" is the root.
std::optional<Error> AsfReader::hierarchy(const TokenLine& line, const std::string& key) {
  if (key == "begin" || key == "end") {
    in_hierarchy_block_ = key == "begin";
    return std::nullopt;
  }
  if (!in_hierarchy_block_) return asf_error(line.number, "hierarchy line outside begin/end");
  auto lacking = [&](std::string_view name) {
    return asf_error(line.number, "hierarchy names bone '" + std::string(name) + "' that :bonedata lacks");
  };
  int parent = -1;
  if (key != "root") {
    auto it = asf_.by_name.find(std::string(line.tokens[0]));
    if (it == asf_.by_name.end()) return lacking(line.tokens[0]);
    parent = it->second;
  }
  for (std::size_t k = 1; k < line.tokens.size(); ++k) {
    auto it = asf_.by_name.find(std::string(line.tokens[k]));
    if (it == asf_.by_name.end()) return lacking(line.tokens[k]);
    Bone& child = asf_.bones[it->second];
    if (child.parent != -1 || std::find(asf_.root_children.begin(), asf_.root_children.end(), it->second) !=
                                  asf_.root_children.end())
      return asf_error(line.number, "bone '" + child.name + "' has two parents");
    if (it->second == parent) return asf_error(line.number, "bone '" + child.name + "' is its own parent");
    child.parent = parent;
    (parent < 0 ? asf_.root_children : asf_.bones[parent].children).push_back(it->second);
  }
  return std::nullopt;
}

Result<Skeleton> AsfReader::finish() {
  if (const Bone* bone = open_bone())
    return asf_error(bone->line, "bone '" + bone->name + "' has no 'end' (file truncated?)");
  if (!saw_bonedata_) return make_error(ErrorCode::kMalformedFile, "ASF: no :bonedata section");
  if (!saw_hierarchy_)
    return make_error(ErrorCode::kMalformedFile, "ASF: no :hierarchy section (file truncated?)");
  // An AMC frame's values: the root's, then each bone's dofs in :bonedata order.
  asf_.value_count = static_cast<int>(asf_.root_order.size());
  for (Bone& bone : asf_.bones) {
    bone.first_value = asf_.value_count;
    asf_.value_count += static_cast<int>(bone.dofs.size());
  }
  return std::move(asf_);
}

}  // namespace

Result<Skeleton> read_asf(std::string_view text) {
  const std::vector<TokenLine> lines = tokenize_lines(text, '#');
  if (lines.empty()) return make_error(ErrorCode::kEmptyInput, "ASF: empty file");
  AsfReader reader;
  for (const TokenLine& line : lines)
    if (auto error = reader.line(line)) return *error;
  return reader.finish();
}

}  // namespace keypose::asf_amc
