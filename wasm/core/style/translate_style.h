// Style translation (issue 25): a recorded segment of person A danced again with person B's factor. The
// segment's task factor is estimated through A's factor (Vasilescu 2002: the motion's action signature with
// the person fixed), so the segment need not be one of the model's tasks; B's factor then renders it.
#pragma once

#include <string>

#include "core/result.h"
#include "core/style/task_synthesis_types.h"

namespace keypose {

// posture: the recorded segment normalised as the model's cells (cut_task_cell), #frames (at least 2) by 99.
// t̃ = [1; t] with t the ridge least-squares solution of d ≈ o_A + G (t̃ ⊗ p̃_A) (the same ridge as the model's
// fit, relative to the spread of its cells), d the segment's style vector; the result is o_B + G (t̃ ⊗ p̃_B),
// rebuilt
// at round(#frames · tempo_B / tempo_A) frames. The recording's own detail that the model does not express
// (its residual) is not carried over. kInvalidArgument for an unknown person (named) or a posture of the
// wrong shape or with non-finite values.
Result<MatrixRX> translate_style(const TaskModel& model, const MatrixRX& posture,
                                 const std::string& from_person, const std::string& to_person);

}  // namespace keypose
