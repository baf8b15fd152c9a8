#include "core/style/recognize_takes.h"

#include <utility>

#include "core/style/assign_segment_roles.h"
#include "core/style/cut_style_segments.h"
#include "core/style/recognize_segments.h"

namespace keypose {

Result<StyleRecognition> recognize_takes(const std::vector<StyleTake>& takes, const StyleOptions& options) {
  auto segments = cut_style_segments(takes, options);
  if (!segments) return segments.error();
  auto with_roles = assign_segment_roles(std::move(segments).value(), options);
  if (!with_roles) return with_roles.error();
  return recognize_segments(std::move(with_roles).value(), options);
}

}  // namespace keypose
