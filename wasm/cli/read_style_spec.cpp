#include "cli/read_style_spec.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "cli/cli_io.h"
#include "cli/read_take_file.h"
#include "core/body/prepare_body_motion.h"

namespace keypose::cli {
namespace {

// A label from the spec: a string as is, a number as its JSON text, null or absent as none.
Result<std::optional<std::string>> label_of(const nlohmann::json& entry, const char* key,
                                            const std::string& where) {
  if (!entry.contains(key) || entry[key].is_null()) return std::optional<std::string>();
  const nlohmann::json& v = entry[key];
  if (v.is_string()) {
    if (v.get<std::string>().empty())
      return make_error(ErrorCode::kInvalidArgument, where + ": \"" + key + "\" is an empty string");
    return std::optional<std::string>(v.get<std::string>());
  }
  if (v.is_number_integer()) return std::optional<std::string>(v.dump());
  return make_error(ErrorCode::kInvalidArgument,
                    where + ": \"" + key + "\" must be a string, an integer or null");
}

}  // namespace

Result<StyleSpec> read_style_spec(const std::string& spec_path) {
  auto bytes = read_file_bytes(spec_path);
  if (!bytes) return bytes.error();
  const nlohmann::json doc = nlohmann::json::parse(bytes->begin(), bytes->end(), nullptr, false);
  if (doc.is_discarded()) return make_error(ErrorCode::kMalformedFile, spec_path + ": not valid JSON");
  if (!doc.is_object() || !doc.contains("segments") || !doc["segments"].is_array())
    return make_error(ErrorCode::kMalformedFile, spec_path + ": expected {\"segments\": [...]}");
  const std::filesystem::path base = std::filesystem::path(spec_path).parent_path();
  StyleSpec out;
  const nlohmann::json& segments = doc["segments"];
  for (size_t s = 0; s < segments.size(); ++s) {
    const nlohmann::json& e = segments[s];
    const std::string where = spec_path + ": segments[" + std::to_string(s) + "]";
    if (!e.is_object() || !e.contains("file") || !e["file"].is_string() || !e.contains("start_frame") ||
        !e["start_frame"].is_number_integer() || !e.contains("end_frame") ||
        !e["end_frame"].is_number_integer())
      return make_error(ErrorCode::kMalformedFile,
                        where + ": needs \"file\" (string), \"start_frame\" and \"end_frame\" (integers)");
    const std::filesystem::path file(e["file"].get<std::string>());
    SpecSegment segment;
    segment.file = (file.is_absolute() ? file : base / file).lexically_normal().string();
    segment.start_frame = e["start_frame"].get<int>();
    segment.end_frame = e["end_frame"].get<int>();
    auto task = label_of(e, "task", where);
    if (!task) return task.error();
    auto person = label_of(e, "person", where);
    if (!person) return person.error();
    segment.task = *task;
    segment.person = *person;
    if (!out.motions.count(segment.file)) {
      auto take = read_take_file(segment.file);
      if (!take) return take.error();
      auto motion = prepare_body_motion(*take);
      if (!motion) return make_error(motion.error().code, segment.file + ": " + motion.error().message);
      out.motions.emplace(segment.file, PreparedMotion{motion->positions.cast<double>(), motion->fps});
    }
    out.segments.push_back(std::move(segment));
  }
  if (out.segments.empty()) return make_error(ErrorCode::kEmptyInput, spec_path + ": no segments");
  return out;
}

}  // namespace keypose::cli
