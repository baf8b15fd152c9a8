#include "core/style/assign_segment_roles.h"

#include <set>
#include <string>
#include <utility>

namespace keypose {
namespace {

bool trainable(const StyleSegment& s, const StyleOptions& options) {
  return s.person && *s.person != options.leave_out_person && s.task != options.leave_out_task;
}

// The first cycle after train_cycle that a trainable segment has, wrapping; -1 when there is none.
int first_other_cycle(const std::vector<StyleSegment>& segments, const StyleOptions& options) {
  int after = -1, before = -1;
  for (const StyleSegment& s : segments) {
    const int c = s.range.cycle;
    if (!trainable(s, options) || c == options.train_cycle) continue;
    int& best = c > options.train_cycle ? after : before;
    if (best < 0 || c < best) best = c;
  }
  return after >= 0 ? after : before;
}

}  // namespace

Result<std::vector<StyleSegment>> assign_segment_roles(std::vector<StyleSegment> segments,
                                                       const StyleOptions& options) {
  if (options.train_cycle < 0 || (options.validation_cycle && *options.validation_cycle < 0))
    return make_error(ErrorCode::kInvalidArgument,
                      "assign_segment_roles: the train cycle and the validation cycle must not be negative");
  const int validation = options.validation_cycle.value_or(first_other_cycle(segments, options));
  std::set<std::pair<std::string, std::string>> cells;
  for (StyleSegment& s : segments) {
    s.role = SegmentRole::kProbe;
    if (!trainable(s, options)) continue;
    if (s.range.cycle == options.train_cycle) {
      if (cells.insert({*s.person, s.task}).second) s.role = SegmentRole::kTrain;
    } else if (options.alien && s.range.cycle == validation) {
      s.role = SegmentRole::kValidation;
    }
  }
  if (cells.empty())
    return make_error(ErrorCode::kNotEnoughData,
                      "assign_segment_roles: no labelled take has a segment in cycle " +
                          std::to_string(options.train_cycle + 1) + " to train on");
  return segments;
}

}  // namespace keypose
