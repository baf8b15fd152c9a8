// The ground truth of a synthetic dance as JSON (truth.json, written by `keypose synth` next to the TRC
// files).
//
// {
//   "format": "keypose-synth-truth", "version": 1,
//   "options": {"performers", "cycles", "keyposes_per_cycle", "beats_per_keypose", "lead_in_beats",
//   "tail_beats",
//               "start_bpm", "end_bpm", "first_beat_s", "fps", "sample_rate", "seed" (a string: 64-bit),
//               "marker_noise_m", "max_timing_offset_s", "keypose_jitter_s", "floor_radius_m", "music"},
//   "fps": 60, "frame_count": 2614, "duration_s": 43.55,
//   "beats": {"times_s": [...], "tempo_bpm": 101.9, "source": "synth"},
//   "music": {"sample_rate": 44100, "sample_count": ..., "duration_s": ...}      (null without music)
//   "markers": ["LFHD", ...],                                                     (column order of the takes)
//   "choreography": {"keyposes": [{"id": 0, "name": "clap_front", "advance_m", "facing_rad",
//                                  "angles_rad": {"trunk_flex": ..., ...}}, ...],
//                    "ready_angles_rad": {...}},
//   "performers": [{
//     "performer": 0, "subject": "Performer 1", "file": "performer-1.trc",
//     "body": {"height_scale", "trunk_ratio", "shoulder_ratio", "arm_ratio", "leg_ratio", "hip_ratio",
//     "head_ratio"}, "style": {"timing_offset_s", "amplitude", "sharpness", "bounce_rad", "step_scale",
//     "angle_jitter_rad",
//               "posture_rad": {...}},
//     "keyposes": {"frames": [...], "times_s": [...], "ids": [...], "beats": [...]},  (beat = index into
//     beats.times_s) "cycle_start_frames": [...],                                                    (cycles
//     + 1 boundaries) "segments": [{"start_frame", "end_frame", "task", "performer", "cycle"}, ...]
//   }, ...]
// }
// Frames are 0-based indices into the takes; a segment's end_frame is the next segment's start_frame.
// Before the first and after the last keypose each performer stands still in the ready pose (lead-in and tail
// beats): that stillness is not a keypose, so precision is meant to be measured between the first and the
// last keypose frame (give or take the matching tolerance).
#pragma once

#include <nlohmann/json.hpp>

#include "core/synth/synthesize_dance.h"

namespace keypose {

nlohmann::json truth_json(const SynthDance& dance);

// The names truth_json uses for the joint angles ("trunk_flex", "r_shoulder_elevation", ...), in JointAngle
// order.
const char* joint_angle_name(int joint);

}  // namespace keypose
