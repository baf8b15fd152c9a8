// One take as the archive index holds it (`keypose index build`, issue 23): the same stages as the app, in
// the app's order, ending in each keypose's bar and count and its pose descriptors.
//
//   with music:    rhythm/onset_strength ─► rhythm/track_beats ─► rhythm/estimate_meter ─► rhythm/count_beats
//                  ─► rhythm/beats_on_motion_clock (music that starts before the dance)
//   without music: keypose/compute_energy ─► rhythm/beats_from_motion ─► rhythm/meter_from_motion ─►
//   count_beats then keypose/extract_keyposes (energy, or optimal with a count or budget) ─►
//   archive/pose_descriptor (and its mirror) at every keypose's frame.
#pragma once

#include <string>
#include <vector>

#include "core/archive/pose_descriptor.h"
#include "core/keypose/extract_keyposes.h"
#include "core/result.h"
#include "core/rhythm/estimate_meter.h"
#include "core/rhythm/track_beats.h"
#include "core/types.h"

namespace keypose {

struct TakeIndexOptions {
  BeatTrackOptions beats;   // the music's beat tracker (the app's defaults)
  KeyposeOptions keyposes;  // method (energy | optimal), optimal count or budget, thresholds
};

struct IndexedKeypose {
  Keypose keypose;  // frame, time_s (from the take's first frame), beat (index into TakeIndex::beats), source
  int bar = 0;      // count_beats: 1 from the first downbeat, 0 for a pickup
  int count = 0;    // 1 .. beats_per_bar
  // The confidence of the keypose's beat (BeatGrid::confidence): a keypose is sought near its beat, so it is
  // as sure as the beat it belongs to.
  double confidence = 0;
  PoseDescriptor descriptor{};
  PoseDescriptor mirrored{};  // mirror_pose_descriptor(descriptor)
};

struct TakeIndex {
  BeatGrid beats;  // on the motion's clock (empty when no_beats is set)
  Meter meter;
  double body_height_m = 0;  // what the descriptors are divided by (pose_descriptor_body_height)
  std::vector<IndexedKeypose> keyposes;
  // A take without music whose motion gives no beat (too short, or without a periodic pulse: a T-pose, a
  // walk of two steps) is still a take of the archive, without keyposes (they are sought near beats): why, in
  // words a person reads, with the beat tracker's own message after it. Empty otherwise.
  std::string no_beats;
};

// motion: a prepared take (#frames by 3·33, body/prepare_body_motion). music: the take's music, or nullptr
// for beats from the motion; music_offset_s: where the motion's frame 0 plays in the music (0: together).
// The meter and counts are found on the whole music before the beats before the dance are dropped, so a bar
// keeps its counts. Errors of the stages are passed on, but for a take without music whose motion has no
// beat (see TakeIndex::no_beats).
Result<TakeIndex> index_take(const BodyMotion& motion, const AudioSignal* music, double music_offset_s,
                             const TakeIndexOptions& options = {});

}  // namespace keypose
