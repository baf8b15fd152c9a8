#include "core/synth/truth_json.h"

#include <string>

namespace keypose {
namespace {

nlohmann::json angles_json(const JointAngles& a) {
  nlohmann::json j = nlohmann::json::object();
  for (int k = 0; k < kJointAngleCount; ++k) j[joint_angle_name(k)] = a[k];
  return j;
}

}  // namespace

const char* joint_angle_name(int joint) {
  static const char* const kNames[kJointAngleCount] = {
      "trunk_flex",       "trunk_side",   "trunk_twist",          "head_flex",
      "head_side",        "head_twist",   "r_shoulder_elevation", "r_shoulder_plane",
      "r_shoulder_twist", "r_elbow_flex", "l_shoulder_elevation", "l_shoulder_plane",
      "l_shoulder_twist", "l_elbow_flex", "r_hip_flex",           "r_hip_abduction",
      "r_knee_flex",      "r_ankle_flex", "l_hip_flex",           "l_hip_abduction",
      "l_knee_flex",      "l_ankle_flex"};
  return joint >= 0 && joint < kJointAngleCount ? kNames[joint] : "";
}

nlohmann::json truth_json(const SynthDance& dance) {
  const SynthOptions& o = dance.truth.options;
  nlohmann::json doc;
  doc["format"] = "keypose-synth-truth";
  doc["version"] = 1;
  doc["options"] = {{"performers", o.performers},
                    {"cycles", o.cycles},
                    {"keyposes_per_cycle", o.keyposes_per_cycle},
                    {"beats_per_keypose", o.beats_per_keypose},
                    {"lead_in_beats", o.lead_in_beats},
                    {"tail_beats", o.tail_beats},
                    {"start_bpm", o.start_bpm},
                    {"end_bpm", o.end_bpm},
                    {"first_beat_s", o.first_beat_s},
                    {"fps", o.fps},
                    {"sample_rate", o.sample_rate},
                    {"seed", std::to_string(o.seed)},
                    {"marker_noise_m", o.marker_noise_m},
                    {"max_timing_offset_s", o.max_timing_offset_s},
                    {"keypose_jitter_s", o.keypose_jitter_s},
                    {"floor_radius_m", o.floor_radius_m},
                    {"music", o.music}};
  const int frames = dance.performers.empty() ? 0 : dance.performers.front().frame_count();
  doc["fps"] = o.fps;
  doc["frame_count"] = frames;
  doc["duration_s"] = o.fps > 0 ? frames / o.fps : 0.0;
  doc["beats"] = {{"times_s", dance.beats.times_s},
                  {"tempo_bpm", dance.beats.tempo_bpm},
                  {"source", beat_source_name(dance.beats.source)}};
  if (dance.music.samples.empty()) {
    doc["music"] = nullptr;
  } else {
    doc["music"] = {{"sample_rate", dance.music.sample_rate},
                    {"sample_count", dance.music.samples.size()},
                    {"duration_s", dance.music.duration_s()}};
  }
  nlohmann::json markers = nlohmann::json::array();
  for (const BodyMarker& m : body_model().markers) markers.push_back(m.name);
  doc["markers"] = markers;

  nlohmann::json keyposes = nlohmann::json::array();
  const Choreography& c = dance.truth.choreography;
  for (size_t i = 0; i < c.keyposes.size(); ++i) {
    const ChoreographyKeypose& k = c.keyposes[i];
    keyposes.push_back({{"id", i},
                        {"name", k.name},
                        {"advance_m", k.advance_m},
                        {"facing_rad", k.facing_rad},
                        {"angles_rad", angles_json(k.angles)}});
  }
  doc["choreography"] = {{"keyposes", keyposes}, {"ready_angles_rad", angles_json(c.ready)}};

  nlohmann::json performers = nlohmann::json::array();
  for (const PerformerTruth& t : dance.truth.performers) {
    const PerformerStyle& s = t.style;
    const BodyProportions& b = s.body;
    nlohmann::json segments = nlohmann::json::array();
    for (const SynthSegment& seg : t.segments)
      segments.push_back({{"start_frame", seg.start_frame},
                          {"end_frame", seg.end_frame},
                          {"task", seg.task},
                          {"performer", seg.performer},
                          {"cycle", seg.cycle}});
    performers.push_back({{"performer", t.performer},
                          {"subject", "Performer " + std::to_string(t.performer + 1)},
                          {"file", "performer-" + std::to_string(t.performer + 1) + ".trc"},
                          {"body",
                           {{"height_scale", b.height_scale},
                            {"trunk_ratio", b.trunk_ratio},
                            {"shoulder_ratio", b.shoulder_ratio},
                            {"arm_ratio", b.arm_ratio},
                            {"leg_ratio", b.leg_ratio},
                            {"hip_ratio", b.hip_ratio},
                            {"head_ratio", b.head_ratio}}},
                          {"style",
                           {{"timing_offset_s", s.timing_offset_s},
                            {"amplitude", s.amplitude},
                            {"sharpness", s.sharpness},
                            {"bounce_rad", s.bounce_rad},
                            {"step_scale", s.step_scale},
                            {"angle_jitter_rad", s.angle_jitter_rad},
                            {"posture_rad", angles_json(s.posture)}}},
                          {"keyposes",
                           {{"frames", t.keypose_frames},
                            {"times_s", t.keypose_times_s},
                            {"ids", t.keypose_ids},
                            {"beats", t.keypose_beats}}},
                          {"cycle_start_frames", t.cycle_start_frames},
                          {"segments", segments}});
  }
  doc["performers"] = performers;
  return doc;
}

}  // namespace keypose
