// The music of a take: the audio file beside it with the same name (wav, flac, ogg, mp3), else the only audio
// file in its folder (datasets such as dance-with-melody keep one audio.mp3 per take folder).
#pragma once

#include <optional>
#include <string>

namespace keypose::cli {

std::optional<std::string> find_audio_beside(const std::string& mocap_path);

}  // namespace keypose::cli
