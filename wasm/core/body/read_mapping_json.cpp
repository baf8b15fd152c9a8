#include "core/body/read_mapping_json.h"

#include <nlohmann/json.hpp>

#include "core/body/body_model.h"
#include "core/body/humanoid_keypoints.h"

namespace keypose {

Result<MappingOverride> read_mapping_json(ByteView bytes) {
  using nlohmann::json;
  const json doc = json::parse(bytes.data, bytes.data + bytes.size, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    return make_error(ErrorCode::kMalformedFile, "mapping: not a JSON object");
  MappingOverride out;
  if (doc.contains("parts")) {
    const json& parts = doc["parts"];
    if (!parts.is_object()) return make_error(ErrorCode::kMalformedFile, "mapping: parts must be an object");
    for (auto it = parts.begin(); it != parts.end(); ++it) {
      const std::string& part = it.key();
      const json& label = it.value();
      if (!label.is_string())
        return make_error(ErrorCode::kMalformedFile, "mapping: parts[\"" + part + "\"] must be a joint name");
      if (keypoint_from_name(part) < 0 && body_model().index_of(part) < 0)
        return make_error(ErrorCode::kInvalidArgument,
                          "mapping: '" + part +
                              "' is not a body part (e.g. \"left elbow\", \"head "
                              "top\") or a body marker (\"LFWT\")");
      out.parts.emplace_back(part, label.get<std::string>());
    }
  }
  if (doc.contains("scale")) {
    if (!doc["scale"].is_number() || !(doc["scale"].get<double>() > 0))
      return make_error(ErrorCode::kMalformedFile, "mapping: scale must be a positive number");
    out.scale = doc["scale"].get<double>();
  }
  return out;
}

}  // namespace keypose
