#include "core/types.h"

namespace keypose {

const char* beat_source_name(BeatSource source) {
  switch (source) {
    case BeatSource::kMusic:
      return "music";
    case BeatSource::kMotion:
      return "motion";
    case BeatSource::kFile:
      return "file";
    case BeatSource::kUser:
      return "user";
    case BeatSource::kSynth:
      return "synth";
  }
  return "unknown";
}

}  // namespace keypose
