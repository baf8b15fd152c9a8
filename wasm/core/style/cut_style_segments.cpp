#include "core/style/cut_style_segments.h"

#include <string>
#include <utility>

namespace keypose {

Result<std::vector<StyleSegment>> cut_style_segments(const std::vector<StyleTake>& takes,
                                                     const StyleOptions& options) {
  if (takes.empty()) return make_error(ErrorCode::kEmptyInput, "cut_style_segments: no takes");
  if (options.vector.frames < 2)
    return make_error(ErrorCode::kInvalidArgument,
                      "cut_style_segments: frames per segment must be 2 or more, not " +
                          std::to_string(options.vector.frames));
  std::vector<StyleSegment> out;
  for (size_t t = 0; t < takes.size(); ++t) {
    const StyleTake& take = takes[t];
    const std::string named =
        "takes[" + std::to_string(t) + "]" + (take.person.empty() ? "" : " ('" + take.person + "')");
    if (!take.positions.allFinite())
      return make_error(ErrorCode::kInvalidArgument, named + ": positions contain non-finite values");
    auto ranges = segment_tasks(take.positions, take.keypose_frames, options.segmentation);
    if (!ranges) return make_error(ranges.error().code, named + ": " + ranges.error().message);
    for (const TaskSegment& r : *ranges) {
      auto v = style_vector(take.positions, r.start_frame, r.end_frame, options.vector);
      if (!v)
        return make_error(v.error().code, named + ": segment at frames " + std::to_string(r.start_frame) +
                                              "–" + std::to_string(r.end_frame) + ": " + v.error().message);
      StyleSegment s;
      s.take = static_cast<int>(t);
      s.range = r;
      s.task = "T" + std::to_string(r.task + 1);
      if (!take.person.empty()) s.person = take.person;
      s.task_is_truth = !take.person.empty();
      s.vector = std::move(v).value();
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace keypose
