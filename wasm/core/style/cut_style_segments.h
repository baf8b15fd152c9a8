// The performers' takes as style segments (dissertation 4.2): each take cut at its keyposes into task
// segments (segment_tasks), each segment normalised and resampled (style_vector) and labelled with its task
// (its place in the cycle) and the take's person.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/style/style_recognition_types.h"

namespace keypose {

// Uses options.segmentation and options.vector. Segments come take by take in frame order, all with the
// probe role; a take without a person gives segments without truth (task_is_truth false). Errors name the
// take as takes[i] ('person'): kInvalidArgument for non-finite positions or options.vector.frames < 2, and
// segment_tasks' and style_vector's errors; kEmptyInput without takes.
Result<std::vector<StyleSegment>> cut_style_segments(const std::vector<StyleTake>& takes,
                                                     const StyleOptions& options = {});

}  // namespace keypose
