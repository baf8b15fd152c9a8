// Decodes an audio file (wav, flac, ogg, mp3: whatever libsndfile reads) into a mono AudioSignal.
#pragma once

#include <string>

#include "core/result.h"
#include "core/types.h"

namespace keypose::cli {

// Channels are averaged into one. kIoError when the file cannot be opened or decoded (libsndfile's message).
Result<AudioSignal> read_audio(const std::string& path);

}  // namespace keypose::cli
