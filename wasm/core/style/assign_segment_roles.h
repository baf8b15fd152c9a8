// The roles of the style experiment's segments (dissertation 4.5): one cycle of every performer builds the
// tensor, with alien recognition a second cycle sets the trained values F_k, and every segment is probed.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/style/style_recognition_types.h"

namespace keypose {

// Uses options.train_cycle, validation_cycle, leave_out_person, leave_out_task and alien. Of the segments
// with a person and neither left out: the first of each (person, task) cell in the train cycle gets the
// train role; with alien, those in the validation cycle (by default the first cycle after the train cycle
// that such a segment has, wrapping) the validation role. Every other segment is a probe.
// kInvalidArgument for a negative train or validation cycle; kNotEnoughData when no segment trains (the
// message names the cycle).
Result<std::vector<StyleSegment>> assign_segment_roles(std::vector<StyleSegment> segments,
                                                       const StyleOptions& options = {});

}  // namespace keypose
