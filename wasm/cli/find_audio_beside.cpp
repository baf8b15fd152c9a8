#include "cli/find_audio_beside.h"

#include <filesystem>
#include <vector>

#include "core/io/text.h"

namespace keypose::cli {
namespace {

bool is_audio(const std::filesystem::path& p) {
  const std::string ext = to_lower(p.extension().string());
  return ext == ".wav" || ext == ".flac" || ext == ".ogg" || ext == ".mp3";
}

}  // namespace

std::optional<std::string> find_audio_beside(const std::string& mocap_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const char* ext : {".wav", ".flac", ".ogg", ".mp3", ".WAV", ".FLAC", ".OGG", ".MP3"}) {
    fs::path p(mocap_path);
    p.replace_extension(ext);
    if (p.string() != mocap_path && fs::is_regular_file(p, ec)) return p.string();
  }
  // A folder that holds exactly one audio file: that file is the take's music.
  fs::path folder = fs::path(mocap_path).parent_path();
  if (folder.empty()) folder = ".";
  std::vector<fs::path> audio;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && is_audio(it->path())) audio.push_back(it->path());
  if (audio.size() == 1) return audio.front().string();
  return std::nullopt;
}

}  // namespace keypose::cli
