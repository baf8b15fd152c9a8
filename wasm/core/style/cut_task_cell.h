// A recorded segment as a cell of the person × task model: cut from a take and normalised as style_vector
// normalises it, but kept at its own frames (the synthesis gives model segments their length back).
#pragma once

#include <string>

#include "core/result.h"
#include "core/style/task_synthesis_types.h"

namespace keypose {

// body_positions: #frames by 3·33; the segment is rows start_frame..end_frame, both included. Uses
// options.normalize. kInvalidArgument for a range outside the take or shorter than two frames, or an empty
// label; normalize_motion's errors otherwise.
Result<TaskCell> cut_task_cell(const MatrixRX& body_positions, int start_frame, int end_frame,
                               const std::string& person, const std::string& task,
                               const StyleVectorOptions& options = {});

// The cell's style vector: its posture resampled to `frames` (style_vector's time normalisation),
// frame-major.
Eigen::VectorXd task_cell_vector(const MatrixRX& posture, int frames);

}  // namespace keypose
