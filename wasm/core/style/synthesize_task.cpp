#include "core/style/synthesize_task.h"

#include "core/style/rebuild_style_segment.h"

namespace keypose {

Result<SynthesizedSegment> synthesize_task(const TaskModel& model, const std::string& person,
                                           const std::string& task, int frames) {
  const int j = model.person_index(person), k = model.task_index(task);
  if (j < 0) return make_error(ErrorCode::kInvalidArgument, "synthesize_task: no person '" + person + "'");
  if (k < 0) return make_error(ErrorCode::kInvalidArgument, "synthesize_task: no task '" + task + "'");
  if (frames < 0 || frames == 1)
    return make_error(ErrorCode::kInvalidArgument, "synthesize_task: " + std::to_string(frames) +
                                                       " frames (2 or more, or 0 for the model's)");
  SynthesizedSegment out;
  out.recorded = model.observed(j, k);
  out.frames = frames ? frames : model.frames_of(j, k);
  auto posture = rebuild_style_segment(model.completion.cell(j, k), out.frames);
  if (!posture) return make_error(posture.error().code, "synthesize_task: " + posture.error().message);
  out.posture = std::move(posture).value();
  return out;
}

}  // namespace keypose
