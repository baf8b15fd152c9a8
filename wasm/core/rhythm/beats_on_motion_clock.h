// Music that starts before the dance (the dataset says where, cli/music_offset_beside.h): beats tracked on
// the whole music, moved onto the motion's clock.
#pragma once

#include "core/types.h"

namespace keypose {

// Each time minus offset_s; the beats before the motion's start (negative times) dropped with their
// confidences. tempo and source kept.
BeatGrid beats_on_motion_clock(const BeatGrid& beats, double offset_s);

}  // namespace keypose
