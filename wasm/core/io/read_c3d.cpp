// The C3D reader composes the file's sections (core/io/c3d_sections.h), in the order the file gives them.
#include "core/io/read_c3d.h"

#include "core/io/c3d_sections.h"

namespace keypose {

bool looks_like_c3d(ByteView bytes) {
  return bytes.data != nullptr && bytes.size >= c3d::kBlock && bytes.data[1] == 0x50 && bytes.data[0] >= 2;
}

Result<Take> read_c3d(ByteView bytes) {
  Take take;
  take.format = "c3d";
  std::vector<std::string>& warnings = take.warnings;

  auto header = c3d::read_header(bytes, warnings);
  if (!header) return header.error();
  const c3d::Parameters params = c3d::read_parameters(bytes, *header, warnings);
  auto layout = c3d::point_layout(bytes, *header, params, warnings);
  if (!layout) return layout.error();
  take.fps = layout->rate;
  auto count = c3d::frame_count(*header, params, warnings);
  if (!count) return count.error();
  std::size_t frames = count->frames;
  const std::size_t analog = c3d::analog_per_frame(*header, params, *layout, frames, warnings);

  // Truncation: fewer than half the declared frames means the counts (not the file's length) are wrong, and
  // reading would give garbage; otherwise the complete frames are read.
  const std::uint64_t frame_bytes = layout->frame_bytes(analog);
  const std::size_t complete = static_cast<std::size_t>(layout->data_bytes / frame_bytes);
  if (frames > complete) {
    const std::string what = count->source + " says " + std::to_string(frames) + " frames of " +
                             std::to_string(layout->used) + " markers but the data section holds " +
                             std::to_string(layout->data_bytes) + " bytes (" + std::to_string(frame_bytes) +
                             " bytes a frame, " + std::to_string(complete) + " complete frames)";
    if (complete == 0 || complete * 2 < frames) return c3d::fail(ErrorCode::kMalformedFile, what);
    warnings.push_back("C3D: " + what + "; read the " + std::to_string(complete) +
                       " complete frames (the file may be truncated)");
    frames = complete;
  }

  take.labels = c3d::point_labels(params, layout->used, warnings);
  take.subject = c3d::subject_of(take.labels, params, warnings);
  const c3d::PointSpace space = c3d::point_space(params, warnings);
  take.source_unit = space.unit;
  take.source_up_axis = space.up;
  c3d::read_points(params, *layout, frame_bytes, frames, space, take);
  return take;
}

}  // namespace keypose
