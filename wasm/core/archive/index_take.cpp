#include "core/archive/index_take.h"

#include "core/keypose/compute_energy.h"
#include "core/rhythm/beats_from_motion.h"
#include "core/rhythm/beats_on_motion_clock.h"
#include "core/rhythm/count_beats.h"
#include "core/rhythm/meter_from_motion.h"
#include "core/rhythm/onset_strength.h"

namespace keypose {
namespace {

struct CountedBeats {
  BeatGrid beats;
  Meter meter;
  BeatCounts counts;
};

Result<CountedBeats> beats_of_music(const AudioSignal& music, double offset_s,
                                    const BeatTrackOptions& options) {
  auto onset = onset_strength(music, options.onset);
  if (!onset) return onset.error();
  auto grid = track_beats(*onset, options);
  if (!grid) return grid.error();
  auto meter = estimate_meter(*onset, grid->times_s);
  if (!meter) return meter.error();
  auto counts =
      count_beats(static_cast<int>(grid->times_s.size()), meter->beats_per_bar, meter->downbeat_phase);
  if (!counts) return counts.error();
  CountedBeats out{beats_on_motion_clock(*grid, offset_s), *meter, {}};
  // The beats dropped are the first ones (times increase): their counts go with them.
  const std::size_t dropped = grid->times_s.size() - out.beats.times_s.size();
  out.counts.bars.assign(counts->bars.begin() + dropped, counts->bars.end());
  out.counts.counts.assign(counts->counts.begin() + dropped, counts->counts.end());
  return out;
}

// As the app does for a take opened without music (bindings/bind_beats_from_motion.cpp).
Result<CountedBeats> beats_of_motion(const BodyMotion& motion) {
  auto energy = compute_energy(motion);
  if (!energy) return energy.error();
  auto grid = beats_from_motion(*energy);
  if (!grid) return grid.error();
  auto meter = meter_from_motion(*energy, grid->times_s);
  if (!meter) return meter.error();
  auto counts =
      count_beats(static_cast<int>(grid->times_s.size()), meter->beats_per_bar, meter->downbeat_phase);
  if (!counts) return counts.error();
  return CountedBeats{std::move(*grid), *meter, std::move(*counts)};
}

}  // namespace

Result<TakeIndex> index_take(const BodyMotion& motion, const AudioSignal* music, double music_offset_s,
                             const TakeIndexOptions& options) {
  auto counted = music ? beats_of_music(*music, music_offset_s, options.beats) : beats_of_motion(motion);
  if (!counted && !music && counted.error().code == ErrorCode::kNotEnoughData) {
    TakeIndex out;
    out.body_height_m = pose_descriptor_body_height(motion);
    out.beats.source = BeatSource::kMotion;
    out.no_beats = "no beat found in the motion, so no keyposes (give the take its music to find them): " +
                   counted.error().message;
    return out;
  }
  if (!counted) return counted.error();
  auto extraction = extract_keyposes(motion, counted->beats, options.keyposes);
  if (!extraction) return extraction.error();

  TakeIndex out;
  out.body_height_m = pose_descriptor_body_height(motion);
  out.keyposes.reserve(extraction->keyposes.size());
  for (const Keypose& k : extraction->keyposes) {
    IndexedKeypose entry;
    entry.keypose = k;
    const auto beat = static_cast<std::size_t>(k.beat);
    if (beat < counted->counts.bars.size()) {
      entry.bar = counted->counts.bars[beat];
      entry.count = counted->counts.counts[beat];
    }
    if (beat < counted->beats.confidence.size()) entry.confidence = counted->beats.confidence[beat];
    entry.descriptor = pose_descriptor(motion, k.frame, out.body_height_m);
    entry.mirrored = mirror_pose_descriptor(entry.descriptor);
    out.keyposes.push_back(std::move(entry));
  }
  out.beats = std::move(counted->beats);
  out.meter = std::move(counted->meter);
  return out;
}

}  // namespace keypose
