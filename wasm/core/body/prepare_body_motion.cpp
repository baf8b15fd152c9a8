#include "core/body/prepare_body_motion.h"

#include <algorithm>
#include <cmath>

#include "core/body/body_model.h"
#include "core/body/fit_upright_and_scale.h"
#include "core/body/group_rigid_clusters.h"
#include "core/body/label_markers_by_geometry.h"
#include "core/body/landmarks_from_marker_clusters.h"
#include "core/body/map_joints_to_body.h"
#include "core/body/map_markers_to_body.h"
#include "core/body/name_marker_clusters.h"
#include "core/body/unlabelled_markers_message.h"
#include "core/signal/fill_gaps.h"
#include "core/signal/gaussian_smooth.h"

namespace keypose {

namespace {

// The marker route: map onto the body model, fill gaps, stand upright at human size, smooth. facts: the take
// as read (its warnings and unit); clusters: how markers were made from segment clusters, when they were.
Result<BodyMotion> prepare_markers(const Take& markers, const Take& facts, const PrepareOptions& options,
                                   Take* release, const ClusterLandmarks* clusters) {
  auto mapped = map_markers_to_body(markers);
  if (!mapped) return mapped.error();
  if (release) release->positions = MatrixRXf(), release->valid = ValidityRX();
  BodyMotion motion = std::move(mapped->motion);
  if (clusters) {
    motion.mapping.rig = clusters->set;
    for (std::size_t b = 0; b < motion.mapping.sources.size(); ++b)
      for (std::size_t i = 0; i < clusters->take.labels.size(); ++i)
        if (motion.mapping.sources[b] == clusters->take.labels[i]) {
          motion.mapping.sources[b] = clusters->sources[i];
          break;
        }
    motion.warnings.insert(motion.warnings.begin(), clusters->note);
  }
  FilledPositions filled = fill_gaps(std::move(motion.positions), mapped->valid);
  motion.filled_share = filled.filled_share;
  const bool unit_stated = facts.format == "c3d" || facts.format == "trc" || facts.format == "magnetic-csv";
  if (!filled.never_valid.empty())
    motion.warnings.push_back(std::to_string(filled.never_valid.size()) + " body markers are never visible");
  motion.positions = std::move(filled.positions);
  fit_upright_and_scale(motion, facts.source_unit, unit_stated, facts.mapping_override.scale);
  motion.positions = gaussian_smooth(std::move(motion.positions), options.smooth_sigma_s * facts.fps);
  for (const auto& w : facts.warnings) motion.warnings.push_back(w);
  return motion;
}

// How many body markers the user assigned by hand (mapping parts named by body marker).
int assigned_markers(const Take& take) {
  int n = 0;
  for (const auto& part : take.mapping_override.parts) n += body_model().index_of(part.first) >= 0;
  return n;
}

// A mapping source written with the clusters' names (HEAD1, HEAD2 (head cluster)) in the file's own labels.
std::string with_file_labels(const std::string& source, const Take& named, const Take& file) {
  std::string out, word;
  auto flush = [&]() {
    const auto it = std::find(named.labels.begin(), named.labels.end(), word);
    out += it != named.labels.end() && !word.empty() ? file.labels[it - named.labels.begin()] : word;
    word.clear();
  };
  for (char c : source) {
    if (c == ',' || c == ' ' || c == '(' || c == ')') {
      flush();
      out += c;
    } else {
      word += c;
    }
  }
  flush();
  return out;
}

// Unlabelled markers: labelled by their places on the body as a first guess, shown as unsure (confidence
// below 1, at most kGeometricGuessShown) for the user to confirm or fix. A guess that too few frames agree on
// is not used: the take is refused with `unlabelled`, the way out by hand.
Result<BodyMotion> prepare_unlabelled(const Take& take, const PrepareOptions& options, Take* release,
                                      const std::string& unlabelled) {
  auto guess = label_markers_by_geometry(take);
  const int agreed = guess ? guess->agreed : 0;
  if (agreed < kGeometricTrusted) {
    // Not at the body markers' places: perhaps rigid clusters, one per segment (active-marker systems).
    auto named = name_marker_clusters(take, group_rigid_clusters(take));
    auto clusters =
        named ? landmarks_from_marker_clusters(named->take) : Result<ClusterLandmarks>(named.error());
    if (!clusters)
      return make_error(
          ErrorCode::kNotEnoughData,
          unlabelled +
              " (labelling them by their places on the body was too unsure: " + std::to_string(agreed) +
              " of 33 body markers agreed; as segment clusters: " + clusters.error().message + ")");
    clusters->take.mapping_override = take.mapping_override;
    clusters->set = "unlabelled marker clusters (a guess)";
    for (std::string& source : clusters->sources) source = with_file_labels(source, named->take, take);
    auto motion = prepare_markers(clusters->take, take, options, release, &*clusters);
    if (!motion) return motion;
    for (double& c : motion->mapping.confidence) c = std::min(c, kGeometricGuessShown);
    motion->warnings.insert(motion->warnings.begin(), named->note);
    return motion;
  }
  Take labelled = take;
  labelled.mapping_override.parts = geometric_label_parts(*guess, take);
  auto motion = prepare_markers(labelled, take, options, release, nullptr);
  if (!motion) return motion;
  BodyMapping& mapping = motion->mapping;
  mapping.rig = "markers labelled by their places (a guess)";
  for (int b = 0; b < kBodyMarkerCount && b < static_cast<int>(mapping.confidence.size()); ++b)
    if (guess->marker[b] >= 0) mapping.confidence[b] = kGeometricGuessShown * guess->confidence[b];
  motion->warnings.insert(motion->warnings.begin(),
                          "the markers are unlabelled: " + std::to_string(agreed) +
                              " of 33 body markers were labelled by their places on the body (a guess over " +
                              std::to_string(guess->frames_used) +
                              " frames; confirm it in the mapping dialog)");
  return motion;
}

// release: the same take, whose positions are freed once mapped (nullptr to keep them).
Result<BodyMotion> prepare(const Take& take, const PrepareOptions& options, Take* release) {
  if (take.frame_count() == 0) return make_error(ErrorCode::kEmptyInput, "the take has no frames");
  if (!(take.fps > 0) || !std::isfinite(take.fps))
    return make_error(ErrorCode::kInvalidArgument, "the take has no valid frame rate");
  // Marker names, or markers the user assigned by hand (however few: what is missing is then said).
  if (count_body_markers(take.labels) >= options.min_body_markers || assigned_markers(take) > 0)
    return prepare_markers(take, take, options, release, nullptr);
  // Markers in numbered segment clusters (OptiTrack Skeleton_LThigh1…, PV1…/LTH1…): landmarks from them.
  auto clusters = landmarks_from_marker_clusters(take);
  if (clusters) {
    clusters->take.mapping_override = take.mapping_override;
    return prepare_markers(clusters->take, take, options, release, &*clusters);
  }
  if (clusters.error().code != ErrorCode::kUnsupportedFormat) return clusters.error();
  if (take.parents.empty())
    if (const std::string unlabelled = unlabelled_markers_message(take.labels); !unlabelled.empty())
      return prepare_unlabelled(take, options, release, unlabelled);
  // Few body marker names: a skeleton (BVH, ASF/AMC, JSON joints), mapped by virtual markers on its joints.
  auto joints = map_joints_to_body(take);
  if (!joints) return joints.error();
  BodyMotion motion = std::move(*joints);
  if (release) release->positions = MatrixRXf(), release->valid = ValidityRX();
  fit_upright_and_scale(motion, take.source_unit, false, take.mapping_override.scale);
  motion.positions = gaussian_smooth(std::move(motion.positions), options.smooth_sigma_s * take.fps);
  for (const auto& w : take.warnings) motion.warnings.push_back(w);
  return motion;
}

}  // namespace

Result<BodyMotion> prepare_body_motion(const Take& take, const PrepareOptions& options) {
  return prepare(take, options, nullptr);
}

Result<BodyMotion> prepare_body_motion(Take&& take, const PrepareOptions& options) {
  return prepare(take, options, &take);
}

}  // namespace keypose
