// The built-in demo: several virtual performers dancing the choreography for several cycles to generated
// music, with the ground truth that every later stage is checked against.
#pragma once

#include <string>
#include <vector>

#include "core/result.h"
#include "core/synth/choreography.h"
#include "core/synth/synth_options.h"
#include "core/types.h"

namespace keypose {

// One motion segment: from one keypose to the next. task = index of the segment within its cycle (the segment
// that starts at the cycle's k-th keypose has task k), so task ids repeat every cycle.
struct SynthSegment {
  int start_frame = 0;
  int end_frame = 0;  // the next keypose's frame (shared with the next segment's start)
  int task = 0;
  int performer = 0;
  int cycle = 0;
};

struct PerformerTruth {
  int performer = 0;  // 0-based; the Take's subject is "Performer <performer + 1>"
  PerformerStyle style;
  // cycles·keyposes_per_cycle + 1 keyposes: the last one is the first keypose again, closing the last cycle.
  std::vector<int> keypose_frames;      // frame index (nearest frame to the keypose time)
  std::vector<double> keypose_times_s;  // the beat time plus the performer's lead/lag and jitter
  std::vector<int> keypose_ids;         // index into the choreography's keyposes (keypose j has id j mod n)
  std::vector<int> keypose_beats;       // index into the beat grid of the beat each keypose belongs to
  std::vector<int> cycle_start_frames;  // cycles + 1 boundaries: the frames of keyposes 0, n, 2n, ...
  std::vector<SynthSegment> segments;   // cycles·keyposes_per_cycle, tiling keypose_frames
};

struct SynthTruth {
  SynthOptions options;
  Choreography choreography;
  std::vector<PerformerTruth> performers;
};

struct SynthDance {
  std::vector<Take> performers;  // positions #frames by 3·33 in body-model order, labels = marker names
  AudioSignal music;             // empty when options.music is false
  BeatGrid beats;                // source kSynth, confidence 1
  SynthTruth truth;
};

// Each performer stands in the ready pose, moves into the first keypose during the beats_per_keypose beats
// before the first keypose beat, dances, and returns to the ready pose after the last keypose (the ready pose
// is not a keypose). Between keyposes the joint angles, the travel along the floor circle and the heading
// follow an ease whose velocity is zero at the keypose, so the whole-body speed has a minimum there.
//
// Beats: lead_in_beats + cycles·keyposes_per_cycle·beats_per_keypose + tail_beats + 1 beats from
// first_beat_s, the tempo of interval i linear in i from start_bpm to end_bpm. Keypose j (j = 0 .. cycles·n)
// falls on beat lead_in_beats + j·beats_per_keypose, shifted by the performer's lead/lag and a small
// per-keypose jitter. The takes last until one second after the last beat (frame f at f / fps s), as does the
// music. Per performer (performer_style): body proportions, lead/lag, amplitude, posture, ease sharpness, dip
// depth and step length, a little variation of every keypose between cycles, and marker noise. Performers
// start spread around a circle of floor_radius_m and travel counter-clockwise along it, turning with it.
// Errors: kInvalidArgument (an option out of its documented range, naming it), kTooLarge (over 1.5e8 values).
Result<SynthDance> synthesize_dance(const SynthOptions& options = {});

}  // namespace keypose
