// Where a take's motion starts in its music. The dance-with-melody dataset keeps it in a config.json beside
// the skeletons: {"start_position": music frame at 25 fps where the dance begins, "end_position": ...}. Beats
// tracked on the whole music are moved onto the motion's clock with it.
#pragma once

#include <string>

#include "core/rhythm/beats_on_motion_clock.h"  // beats_on_motion_clock, which moves the beats by it

namespace keypose::cli {

// Seconds into the music at which the take's frame 0 plays; 0 when nothing beside the take says otherwise.
double music_offset_beside(const std::string& mocap_path);

}  // namespace keypose::cli
