#include "cli/find_audio_beside.h"

#include <filesystem>

namespace keypose::cli {

std::optional<std::string> find_audio_beside(const std::string& mocap_path) {
  namespace fs = std::filesystem;
  for (const char* ext : {".wav", ".flac", ".ogg", ".mp3", ".WAV", ".FLAC", ".OGG", ".MP3"}) {
    fs::path p(mocap_path);
    p.replace_extension(ext);
    std::error_code ec;
    if (p.string() != mocap_path && fs::is_regular_file(p, ec)) return p.string();
  }
  return std::nullopt;
}

}  // namespace keypose::cli
