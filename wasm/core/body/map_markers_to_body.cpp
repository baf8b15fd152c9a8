#include "core/body/map_markers_to_body.h"

#include <algorithm>
#include <cctype>

#include "core/body/body_frame.h"
#include "core/body/body_model.h"

namespace keypose {

namespace {

std::string upper_name(const std::string& label) {
  const auto colon = label.find_last_of(':');
  std::string name = colon == std::string::npos ? label : label.substr(colon + 1);
  const auto first = name.find_first_not_of(" \t");
  const auto last = name.find_last_not_of(" \t");
  name = first == std::string::npos ? "" : name.substr(first, last - first + 1);
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::toupper(c); });
  return name;
}

}  // namespace

int body_marker_for_label(const std::string& label) {
  return body_model().index_of(upper_name(label));
}

int count_body_markers(const std::vector<std::string>& labels) {
  std::vector<bool> seen(kBodyMarkerCount, false);
  for (const auto& l : labels)
    if (const int b = body_marker_for_label(l); b >= 0) seen[b] = true;
  return static_cast<int>(std::count(seen.begin(), seen.end(), true));
}

Result<MappedMarkers> map_markers_to_body(const Take& take) {
  const BodyModel& model = body_model();
  const Eigen::Index frames = take.positions.rows();
  if (frames == 0) return make_error(ErrorCode::kEmptyInput, "the take has no frames");
  std::vector<int> source(kBodyMarkerCount, -1);
  for (int m = 0; m < take.marker_count(); ++m)
    if (const int b = body_marker_for_label(take.labels[m]); b >= 0 && source[b] < 0) source[b] = m;

  std::vector<std::string> missing_frame;
  auto require = [&](const std::vector<int>& markers) {
    for (int b : markers)  // the groups overlap (the waist is both centre and back): name each marker once
      if (source[b] < 0 &&
          std::find(missing_frame.begin(), missing_frame.end(), model.markers[b].name) == missing_frame.end())
        missing_frame.push_back(model.markers[b].name);
  };
  require(model.center_markers);
  require(model.frame_up_markers);
  require(model.frame_front_markers);
  require(model.frame_back_markers);
  if (!missing_frame.empty()) {
    std::string names;
    for (const auto& n : missing_frame) names += (names.empty() ? "" : ", ") + n;
    return make_error(ErrorCode::kNotEnoughData,
                      "the body frame needs the waist and trunk markers; missing: " + names);
  }

  MappedMarkers out;
  BodyMotion& motion = out.motion;
  motion.fps = take.fps;
  motion.positions = MatrixRX::Zero(frames, 3 * kBodyMarkerCount);
  motion.found = ValidityRX::Zero(1, kBodyMarkerCount);
  motion.synthesized = ValidityRX::Zero(1, kBodyMarkerCount);
  out.valid = ValidityRX::Ones(frames, kBodyMarkerCount);
  for (int b = 0; b < kBodyMarkerCount; ++b) {
    if (source[b] < 0) continue;
    motion.found(0, b) = 1;
    motion.positions.middleCols(3 * b, 3) = take.positions.middleCols(3 * source[b], 3);
    if (take.valid.rows() == frames) out.valid.col(b) = take.valid.col(source[b]);
  }

  // Synthesise what is missing, parents first (levels increase away from the centre).
  std::vector<int> order(kBodyMarkerCount);
  for (int b = 0; b < kBodyMarkerCount; ++b) order[b] = b;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return model.markers[a].level < model.markers[b].level; });
  bool any_missing = false;
  for (int b : order) any_missing |= source[b] < 0;
  if (any_missing) {
    const BodyFrames frames_of_body = body_frames(motion.positions);
    const Eigen::Vector3d rest_center = model.rest_center();
    std::string names;
    for (int b : order) {
      if (source[b] >= 0) continue;
      const BodyMarker& marker = model.markers[b];
      const Eigen::Vector3d parent_rest =
          marker.parent == kBodyCenter ? rest_center : model.markers[marker.parent].rest;
      const Eigen::Vector3d offset = marker.rest - parent_rest;
      for (Eigen::Index t = 0; t < frames; ++t) {
        const Eigen::Matrix3d axes = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
            frames_of_body.rotation.row(t).data());
        const Eigen::Vector3d parent =
            marker.parent == kBodyCenter
                ? Eigen::Vector3d(frames_of_body.origin.row(t).transpose())
                : Eigen::Vector3d(motion.positions.block<1, 3>(t, 3 * marker.parent).transpose());
        motion.positions.block<1, 3>(t, 3 * b) = (parent + axes * offset).transpose();
        out.valid(t, b) = marker.parent == kBodyCenter ? 1 : out.valid(t, marker.parent);
      }
      motion.synthesized(0, b) = 1;
      names += (names.empty() ? "" : ", ") + marker.name;
    }
    motion.warnings.push_back("body markers not in the file, placed from the body model: " + names);
  }
  return out;
}

}  // namespace keypose
