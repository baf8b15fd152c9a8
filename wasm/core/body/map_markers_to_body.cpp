#include "core/body/map_markers_to_body.h"

#include <algorithm>
#include <cctype>
#include <map>

#include <Eigen/Geometry>

#include "core/body/body_frame.h"
#include "core/body/body_model.h"
#include "core/body/marker_set_aliases.h"

namespace keypose {

int body_marker_for_label(const std::string& label) {
  return body_model().index_of(body_marker_alias(marker_base_name(label)));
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
  // The user's assignments first (body marker → the file's label), then the names.
  for (const auto& [part, label] : take.mapping_override.parts)
    if (const int b = model.index_of(part); b >= 0)
      for (int m = 0; m < take.marker_count(); ++m)
        if (take.labels[m] == label) source[b] = m;
  for (int m = 0; m < take.marker_count(); ++m)
    if (const int b = body_marker_for_label(take.labels[m]); b >= 0 && source[b] < 0) source[b] = m;

  MappedMarkers out;
  BodyMotion& motion = out.motion;
  motion.fps = take.fps;
  motion.positions = MatrixRXf::Zero(frames, 3 * kBodyMarkerCount);
  motion.found = ValidityRX::Zero(1, kBodyMarkerCount);
  motion.synthesized = ValidityRX::Zero(1, kBodyMarkerCount);
  out.valid = ValidityRX::Ones(frames, kBodyMarkerCount);
  for (int b = 0; b < kBodyMarkerCount; ++b) {
    if (source[b] < 0) continue;
    motion.found(0, b) = 1;
    motion.positions.middleCols(3 * b, 3) = take.positions.middleCols(3 * source[b], 3);
    if (take.valid.rows() == frames) out.valid.col(b) = take.valid.col(source[b]);
  }
  // Body marker b at frame t, read and written in double (the positions are floats).
  auto point = [&](Eigen::Index t, int b) -> Eigen::Vector3d {
    return motion.positions.block<1, 3>(t, 3 * b).transpose().cast<double>();
  };
  auto place = [&](Eigen::Index t, int b, const Eigen::Vector3d& p) {
    motion.positions.block<1, 3>(t, 3 * b) = p.transpose().cast<float>();
  };
  auto col = [&](const char* name) { return model.index_of(name); };
  auto have = [&](const char* name) { return motion.found(0, col(name)) != 0; };

  // Plug-in Gait's single sacrum marker stands for both back waist markers, 4.5 cm either side of it.
  int sacrum = -1;
  for (int m = 0; m < take.marker_count(); ++m)
    if (marker_base_name(take.labels[m]) == "SACR") sacrum = m;
  if (sacrum >= 0 && !have("LBWT") && !have("RBWT") && have("LFWT") && have("RFWT")) {
    for (Eigen::Index t = 0; t < frames; ++t) {
      const Eigen::Vector3d s = take.positions.block<1, 3>(t, 3 * sacrum).transpose().cast<double>();
      const Eigen::Vector3d across = (point(t, col("RFWT")) - point(t, col("LFWT"))).normalized();
      place(t, col("LBWT"), s - 0.045 * across);
      place(t, col("RBWT"), s + 0.045 * across);
    }
    for (const char* n : {"LBWT", "RBWT"}) {
      motion.found(0, col(n)) = 1;
      if (take.valid.rows() == frames) out.valid.col(col(n)) = take.valid.col(sacrum);
    }
    motion.warnings.push_back("LBWT and RBWT derived from the sacrum marker (SACR), 4.5 cm either side");
  }

  // Markers other sets place elsewhere, derived where the anatomy allows: CLAV midway between Plug-in Gait's
  // clavicle markers (LCLA/RCLA); the thigh marker midway down the thigh from the greater trochanter (ISB
  // L_FTC) to the knee.
  auto label_index = [&](const char* base) {
    for (int m = 0; m < take.marker_count(); ++m)
      if (marker_base_name(take.labels[m]) == base) return m;
    return -1;
  };
  auto derive = [&](const char* name, int a, int b_label, int b_marker, const char* told) {
    if (col(name) < 0 || have(name) || a < 0 || (b_label < 0 && b_marker < 0)) return;
    for (Eigen::Index t = 0; t < frames; ++t) {
      const Eigen::Vector3d pa = take.positions.block<1, 3>(t, 3 * a).transpose().cast<double>();
      const Eigen::Vector3d pb =
          b_label >= 0
              ? Eigen::Vector3d(take.positions.block<1, 3>(t, 3 * b_label).transpose().cast<double>())
              : point(t, b_marker);
      place(t, col(name), 0.5 * (pa + pb));
      if (take.valid.rows() == frames)
        out.valid(t, col(name)) =
            take.valid(t, a) && (b_label >= 0 ? take.valid(t, b_label) : out.valid(t, b_marker));
    }
    motion.found(0, col(name)) = 1;
    motion.warnings.push_back(std::string(name) + " derived: " + told);
  };
  derive("CLAV", label_index("LCLA"), label_index("RCLA"), -1, "midway between LCLA and RCLA");
  derive("LTHI", label_index("L_FTC"), -1, have("LKNE") ? col("LKNE") : -1, "midway from L_FTC to the knee");

  std::vector<std::string> missing_waist;
  for (int b : model.center_markers)
    if (!motion.found(0, b)) missing_waist.push_back(model.markers[b].name);
  if (!missing_waist.empty()) {
    std::string names;
    for (const auto& n : missing_waist) names += (names.empty() ? "" : ", ") + n;
    return make_error(
        ErrorCode::kNotEnoughData,
        "the body frame needs the four waist markers (LFWT/LASI, RFWT/RASI, LBWT/LPSI, RBWT/RPSI, "
        "or SACR for both back ones); missing: " +
            names);
  }

  // No trunk markers (a lower-body gait set): C7 and CLAV stand on the pelvis where the rest pose puts them,
  // so that the body frame exists; the take keeps its legs' motion but cannot be normalised by the trunk.
  if (!have("C7") || !have("CLAV")) {
    const bool trunk_less = !have("C7") && !have("CLAV");
    const Eigen::Vector3d rest_center = model.rest_center();
    for (Eigen::Index t = 0; t < frames; ++t) {
      auto p = [&](const char* n) { return point(t, col(n)); };
      const Eigen::Vector3d centre = 0.25 * (p("LFWT") + p("RFWT") + p("LBWT") + p("RBWT"));
      const Eigen::Vector3d x = (p("RFWT") - p("LFWT")).normalized();
      Eigen::Vector3d y = 0.5 * (p("LFWT") + p("RFWT") - p("LBWT") - p("RBWT"));
      y = (y - y.dot(x) * x).normalized();
      Eigen::Matrix3d axes;
      axes << x, y, x.cross(y);
      for (const char* n : {"C7", "CLAV"}) {
        if (have(n)) continue;
        const char* other = n[0] == 'C' && n[1] == '7' ? "CLAV" : "C7";
        const Eigen::Vector3d& rest = model.markers[col(n)].rest;
        place(t, col(n),
              trunk_less ? centre + axes * (rest - rest_center)
                         : p(other) + axes * (rest - model.markers[col(other)].rest));
      }
    }
    for (const char* n : {"C7", "CLAV"})
      if (!have(n)) motion.synthesized(0, col(n)) = 1;
    if (trunk_less)
      motion.mapping.analyses_unavailable.push_back(
          "normalisation by the trunk (no C7 or CLAV: the upper body is placed from the pelvis, not "
          "measured)");
  }
  std::vector<bool> placed(kBodyMarkerCount, false);
  for (int b = 0; b < kBodyMarkerCount; ++b) placed[b] = motion.found(0, b) != 0;
  placed[col("C7")] = placed[col("CLAV")] = true;

  // Synthesise what is missing, parents first (levels increase away from the centre).
  std::vector<int> order(kBodyMarkerCount);
  for (int b = 0; b < kBodyMarkerCount; ++b) order[b] = b;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return model.markers[a].level < model.markers[b].level; });
  bool any_missing = false;
  for (int b : order) any_missing |= !placed[b];
  if (any_missing) {
    const BodyFrames frames_of_body = body_frames(motion.positions);
    const Eigen::Vector3d rest_center = model.rest_center();
    std::string names;
    for (int b : order) {
      if (placed[b]) continue;
      const BodyMarker& marker = model.markers[b];
      const Eigen::Vector3d parent_rest =
          marker.parent == kBodyCenter ? rest_center : model.markers[marker.parent].rest;
      const Eigen::Vector3d offset = marker.rest - parent_rest;
      for (Eigen::Index t = 0; t < frames; ++t) {
        const Eigen::Matrix3d axes = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
            frames_of_body.rotation.row(t).data());
        const Eigen::Vector3d parent = marker.parent == kBodyCenter
                                           ? Eigen::Vector3d(frames_of_body.origin.row(t).transpose())
                                           : point(t, marker.parent);
        place(t, b, parent + axes * offset);
        out.valid(t, b) = marker.parent == kBodyCenter ? 1 : out.valid(t, marker.parent);
      }
      motion.synthesized(0, b) = 1;
      names += (names.empty() ? "" : ", ") + marker.name;
    }
    motion.warnings.push_back("body markers not in the file, placed from the body model: " + names);
  }

  // What was mapped, for the user: the set, each body marker's label, what is missing.
  std::map<std::string, int> sets;
  for (int b = 0; b < kBodyMarkerCount; ++b) {
    const BodyMarker& marker = model.markers[b];
    motion.mapping.parts.push_back(marker.name);
    motion.mapping.sources.push_back(source[b] >= 0 ? take.labels[source[b]] : "");
    motion.mapping.confidence.push_back(motion.found(0, b) ? 1.0 : 0.0);
    if (!motion.found(0, b)) motion.mapping.missing.push_back(marker.name);
    if (source[b] >= 0) {
      std::string set;
      const bool by_name = body_marker_alias(marker_base_name(take.labels[source[b]]), &set) == marker.name;
      ++sets[!by_name ? "hand-assigned" : set.empty() ? "Vicon" : set];
    }
  }
  std::string rig;
  int most = 0;
  for (const auto& [set, n] : sets)  // a named set before the plain Vicon names it shares (Plug-in Gait)
    if (set != "Vicon" && n > most) most = n, rig = set;
  if (rig.empty()) rig = "Vicon";
  motion.mapping.rig = rig + " markers";
  const bool arms = have("LELB") || have("RELB") || have("LWRA") || have("RWRA");
  if (!arms)
    motion.mapping.analyses_unavailable.push_back("arm energy (no arm markers: the arms follow the trunk)");
  const bool feet =
      have("LHEE") || have("RHEE") || have("LTOE") || have("RTOE") || have("LMT5") || have("RMT5");
  if (!feet)
    motion.mapping.analyses_unavailable.push_back(
        "foot direction (no heel or toe markers: the feet point where the pelvis faces)");
  const bool head = have("LFHD") || have("RFHD") || have("LBHD") || have("RBHD");
  if (!head)
    motion.mapping.analyses_unavailable.push_back(
        "head motion (no head markers: the head follows the trunk)");
  return out;
}

}  // namespace keypose
