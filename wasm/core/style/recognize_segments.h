// The style experiment on segments whose roles are set (dissertation 4.4-4.5): the segments with the train
// role build the multi-factor tensor model (eq. 4.1, build_tensor_model); every segment is recognised in the
// task mode and the people mode as a known component (4.4.1, eqs 4.2-4.3, recognize_known) or, with alien,
// assigned to the categories whose trained range admits it or declared new (4.4.2, eqs 4.4-4.5,
// recognize_alien, with F_k from the validation segments, trained_variation); the nearest training segment
// is the baseline (nearest_neighbour). The probes with a truth are counted: confusion, accuracy.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/style/style_recognition_types.h"

namespace keypose {

// segments: style vectors of one length, roles set (assign_segment_roles, or the caller's own split); a
// training segment needs a person and a task, at most one per (person, task) cell;
// missing cells are completed (build_tensor_model; StyleRecognition::filled_cells counts them). Uses
// options.recognize_tasks / recognize_people, alien, the threshold shares, trained_statistic, model and
// recognition. Result: the segments, the model, and per mode recognised a ModeRecognition with one
// SegmentRecognition per segment (train and validation segments too; only probes are counted).
// kInvalidArgument for a threshold share outside [0, 1) or a training segment without labels;
// kNotEnoughData without a training segment, or with alien when a category has no validation segment (the
// message says a second cycle is needed); build_tensor_model's and recognize_known's errors otherwise.
Result<StyleRecognition> recognize_segments(std::vector<StyleSegment> segments,
                                            const StyleOptions& options = {});

}  // namespace keypose
