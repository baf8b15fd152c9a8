#include "core/synth/synthesize_dance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/body/body_model.h"
#include "core/synth/pose_body.h"
#include "core/synth/synthesize_music.h"

namespace keypose {
namespace {

constexpr double kPi = 3.14159265358979323846;

Result<bool> check_options(const SynthOptions& o) {
  auto bad = [](const std::string& what) {
    return make_error(ErrorCode::kInvalidArgument, "synthesize_dance: " + what);
  };
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!in(o.performers, 1, 32))
    return bad("performers " + std::to_string(o.performers) + " is outside 1..32");
  if (!in(o.cycles, 1, 64)) return bad("cycles " + std::to_string(o.cycles) + " is outside 1..64");
  if (!in(o.keyposes_per_cycle, 2, 16))
    return bad("keyposes_per_cycle " + std::to_string(o.keyposes_per_cycle) + " is outside 2..16");
  if (!in(o.beats_per_keypose, 1, 8))
    return bad("beats_per_keypose " + std::to_string(o.beats_per_keypose) + " is outside 1..8");
  if (!in(o.lead_in_beats, 0, 32) || !in(o.tail_beats, 0, 32))
    return bad("lead_in_beats and tail_beats must be 0..32");
  if (!in(o.start_bpm, 30, 300) || !in(o.end_bpm, 30, 300))
    return bad("tempo " + std::to_string(o.start_bpm) + " -> " + std::to_string(o.end_bpm) +
               " BPM is outside 30..300");
  if (!in(o.first_beat_s, 0, 10)) return bad("first_beat_s must be 0..10 s");
  if (!in(o.fps, 1, 1000)) return bad("fps " + std::to_string(o.fps) + " is outside 1..1000");
  if (o.music && !in(o.sample_rate, 8000, 192000))
    return bad("sample_rate " + std::to_string(o.sample_rate) + " Hz is outside 8000..192000");
  if (!in(o.marker_noise_m, 0, 0.05)) return bad("marker_noise_m must be 0..0.05 m");
  if (!in(o.max_timing_offset_s, 0, 0.1) || !in(o.keypose_jitter_s, 0, 0.05))
    return bad("max_timing_offset_s must be 0..0.1 s and keypose_jitter_s 0..0.05 s");
  if (!in(o.floor_radius_m, 0, 20)) return bad("floor_radius_m must be 0..20 m");
  return true;
}

// Beat i at first_beat_s plus the intervals before it; the tempo of interval i is linear in i from start_bpm
// (first interval) to end_bpm (last interval).
BeatGrid beat_grid(const SynthOptions& o, int beat_count) {
  BeatGrid grid;
  grid.source = BeatSource::kSynth;
  grid.times_s.resize(beat_count);
  grid.confidence.assign(beat_count, 1.0);
  grid.times_s[0] = o.first_beat_s;
  const int intervals = beat_count - 1;
  for (int i = 0; i < intervals; ++i) {
    const double share = intervals > 1 ? static_cast<double>(i) / (intervals - 1) : 0.0;
    const double bpm = o.start_bpm + (o.end_bpm - o.start_bpm) * share;
    grid.times_s[i + 1] = grid.times_s[i] + 60.0 / bpm;
  }
  grid.tempo_bpm =
      intervals > 0 ? 60.0 * intervals / (grid.times_s.back() - grid.times_s.front()) : o.start_bpm;
  return grid;
}

// A state the motion passes through: a keypose (or the ready pose) at a time, with the distance travelled
// along the floor circle and the heading relative to the direction of travel.
struct Knot {
  double t = 0;
  JointAngles angles{};
  double arc_m = 0;
  double facing_rad = 0;
};

// 0 → 1 with zero velocity at both ends; a larger exponent lingers longer near the ends (the brief hold) and
// moves faster in the middle.
double ease(double u, double sharpness) {
  const double a = std::pow(u, sharpness), b = std::pow(1 - u, sharpness);
  return a / (a + b);
}

}  // namespace

Result<SynthDance> synthesize_dance(const SynthOptions& o) {
  if (auto ok = check_options(o); !ok) return ok.error();
  const int per_cycle = o.keyposes_per_cycle;
  const int bpk = o.beats_per_keypose;
  const int keypose_count = o.cycles * per_cycle + 1;
  const int first_keypose_beat = o.lead_in_beats;
  const int last_keypose_beat = first_keypose_beat + o.cycles * per_cycle * bpk;
  const int beat_count = last_keypose_beat + o.tail_beats + 1;

  SynthDance dance;
  dance.beats = beat_grid(o, beat_count);
  const std::vector<double>& beats = dance.beats.times_s;
  const double duration = beats.back() + 1.0;
  const int frames = static_cast<int>(std::floor(duration * o.fps)) + 1;
  const double values = static_cast<double>(frames) * o.performers * 3 * kBodyMarkerCount;
  if (values > 1.5e8)
    return make_error(ErrorCode::kTooLarge, "synthesize_dance: " + std::to_string(frames) + " frames x " +
                                                std::to_string(o.performers) +
                                                " performers is too much motion");

  dance.truth.options = o;
  dance.truth.choreography = make_choreography(per_cycle);
  const Choreography& choreo = dance.truth.choreography;
  const BodyModel& model = body_model();

  for (int p = 0; p < o.performers; ++p) {
    PerformerTruth truth;
    truth.performer = p;
    truth.style = performer_style(p, o.seed, o.max_timing_offset_s);
    const PerformerStyle& style = truth.style;
    const BodyShape shape = body_shape(style.body);
    SynthRandom variation(o.seed, 2000 + static_cast<std::uint64_t>(p));
    SynthRandom noise(o.seed, 3000 + static_cast<std::uint64_t>(p));

    JointAngles ready = choreo.ready;
    for (int j = 0; j < kJointAngleCount; ++j) ready[j] += style.posture[j];

    std::vector<Knot> knots;
    if (o.lead_in_beats > 0) {
      const int beat = std::max(0, first_keypose_beat - bpk);
      knots.push_back({beats[beat] + style.timing_offset_s, ready, 0.0, 0.0});
    }
    double arc = 0;
    for (int j = 0; j < keypose_count; ++j) {
      const int id = j % per_cycle;
      const ChoreographyKeypose& k = choreo.keyposes[id];
      const int beat = first_keypose_beat + j * bpk;
      Knot knot;
      knot.t =
          beats[beat] + style.timing_offset_s + variation.uniform(-o.keypose_jitter_s, o.keypose_jitter_s);
      for (int a = 0; a < kJointAngleCount; ++a) {
        const double jitter = style.angle_jitter_rad * std::clamp(variation.normal(), -2.5, 2.5);
        knot.angles[a] =
            choreo.ready[a] + style.amplitude * (k.angles[a] - choreo.ready[a]) + style.posture[a] + jitter;
      }
      arc += style.step_scale * k.advance_m;
      knot.arc_m = arc;
      knot.facing_rad = k.facing_rad;
      knots.push_back(knot);
      truth.keypose_times_s.push_back(knot.t);
      truth.keypose_frames.push_back(
          std::clamp(static_cast<int>(std::lround(knot.t * o.fps)), 0, frames - 1));
      truth.keypose_ids.push_back(id);
      truth.keypose_beats.push_back(beat);
    }
    if (o.tail_beats > 0) {
      const int beat = last_keypose_beat + std::min(o.tail_beats, bpk);
      knots.push_back({beats[beat] + style.timing_offset_s, ready, arc, 0.0});
    }
    for (int c = 0; c <= o.cycles; ++c)
      truth.cycle_start_frames.push_back(truth.keypose_frames[c * per_cycle]);
    for (int s = 0; s + 1 < keypose_count; ++s)
      truth.segments.push_back(
          {truth.keypose_frames[s], truth.keypose_frames[s + 1], s % per_cycle, p, s / per_cycle});

    Take take;
    take.positions.resize(frames, 3 * kBodyMarkerCount);
    take.valid = ValidityRX::Ones(frames, kBodyMarkerCount);
    take.fps = o.fps;
    for (const BodyMarker& m : model.markers) take.labels.push_back(m.name);
    take.format = "synth";
    take.source_unit = "m";
    take.source_up_axis = 'z';
    take.subject = "Performer " + std::to_string(p + 1);

    // Performers start spread around the circle and travel counter-clockwise, facing along the circle.
    const double start_angle = 2 * kPi * p / o.performers;
    const double radius = std::max(o.floor_radius_m, 0.5);
    const double noise_sigma = o.marker_noise_m / std::sqrt(3.0);
    size_t seg = 0;
    for (int f = 0; f < frames; ++f) {
      const double t = f / o.fps;
      while (seg + 1 < knots.size() && t >= knots[seg + 1].t) ++seg;
      JointAngles angles;
      double arc_m, facing;
      if (seg + 1 >= knots.size() || t <= knots[seg].t) {
        const Knot& k = seg + 1 >= knots.size() ? knots.back() : knots[seg];
        angles = k.angles;
        arc_m = k.arc_m;
        facing = k.facing_rad;
      } else {
        const Knot& a = knots[seg];
        const Knot& b = knots[seg + 1];
        const double s = ease((t - a.t) / (b.t - a.t), style.sharpness);
        for (int j = 0; j < kJointAngleCount; ++j) angles[j] = a.angles[j] + s * (b.angles[j] - a.angles[j]);
        // The dip between keyposes: knees bend (hips and ankles half as much), back up at the keypose.
        const double dip = style.bounce_rad * std::sin(kPi * s);
        angles[kRKneeFlex] += dip;
        angles[kLKneeFlex] += dip;
        for (JointAngle j : {kRHipFlex, kLHipFlex, kRAnkleFlex, kLAnkleFlex}) angles[j] += dip / 2;
        arc_m = a.arc_m + s * (b.arc_m - a.arc_m);
        facing = a.facing_rad + s * (b.facing_rad - a.facing_rad);
      }
      const double theta = start_angle + arc_m / radius;
      const BodyPlacement place{radius * std::cos(theta), radius * std::sin(theta), theta + facing};
      Eigen::RowVectorXd pose = pose_body(shape, angles, place);
      if (o.marker_noise_m > 0)
        for (int c = 0; c < 3 * kBodyMarkerCount; ++c) pose(c) += noise_sigma * noise.normal();
      take.positions.row(f) = pose.cast<float>();
    }
    dance.performers.push_back(std::move(take));
    dance.truth.performers.push_back(std::move(truth));
  }

  if (o.music) {
    MusicOptions music;
    music.sample_rate = o.sample_rate;
    music.seed = o.seed;
    music.beats_per_bar = 4;
    music.phrase_beats = per_cycle * bpk;
    music.melody_start_beat = first_keypose_beat;
    music.duration_s = frames / o.fps;
    auto audio = synthesize_music(dance.beats, music);
    if (!audio) return audio.error();
    dance.music = std::move(audio).value();
  }
  return dance;
}

}  // namespace keypose
