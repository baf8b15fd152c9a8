#include "cli/music_offset_beside.h"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

namespace keypose::cli {

namespace {
constexpr double kDanceWithMelodyMusicFps = 25;  // the dataset's music frame rate (its SOURCE notes)
}

double music_offset_beside(const std::string& mocap_path) {
  namespace fs = std::filesystem;
  const fs::path config = fs::path(mocap_path).parent_path() / "config.json";
  std::ifstream in(config);
  if (!in) return 0;
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!doc.is_object() || !doc.contains("start_position") || !doc["start_position"].is_number()) return 0;
  const double start = doc["start_position"].get<double>();
  return start > 0 ? start / kDanceWithMelodyMusicFps : 0;
}

}  // namespace keypose::cli
