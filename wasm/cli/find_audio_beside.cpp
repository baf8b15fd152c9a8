#include "cli/find_audio_beside.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <vector>

namespace keypose::cli {
namespace {

bool is_audio(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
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
