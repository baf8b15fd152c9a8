// The style experiment on performers' takes (dissertation chapter 4, as the app runs it): the takes cut into
// task segments at their keyposes (cut_style_segments), one cycle of every performer trains and with alien
// another sets F_k (assign_segment_roles), every segment recognised as a task and a person
// (recognize_segments: eqs 4.1-4.5, the nearest-neighbour baseline, confusion and accuracy).
#pragma once

#include <vector>

#include "core/result.h"
#include "core/style/style_recognition_types.h"

namespace keypose {

// takes: prepared body motions (#frames by 3·33) with increasing keypose frames and a person (empty: probed
// only). Errors name the take (takes[i] ('person')) or the option; see the three stages.
Result<StyleRecognition> recognize_takes(const std::vector<StyleTake>& takes,
                                         const StyleOptions& options = {});

}  // namespace keypose
