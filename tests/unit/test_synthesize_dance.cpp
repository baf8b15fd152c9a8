#include "core/synth/synthesize_dance.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "core/body/body_frame.h"
#include "core/body/body_model.h"
#include "core/synth/truth_json.h"
#include "support/test_data.h"

namespace keypose {
namespace {

// Whole-body speed per frame: the sum of the markers' speeds (central differences; one-sided at the ends),
// m/s.
std::vector<double> body_speed(const MatrixRX& positions, double fps) {
  const int frames = static_cast<int>(positions.rows());
  std::vector<double> speed(frames, 0.0);
  for (int f = 0; f < frames; ++f) {
    const int a = std::max(0, f - 1), b = std::min(frames - 1, f + 1);
    double sum = 0;
    for (int m = 0; m < kBodyMarkerCount; ++m)
      sum += (positions.block<1, 3>(b, 3 * m) - positions.block<1, 3>(a, 3 * m)).norm();
    speed[f] = sum * fps / (b - a);
  }
  return speed;
}

std::vector<double> moving_average(const std::vector<double>& x, int half) {
  std::vector<double> out(x.size());
  for (int i = 0; i < static_cast<int>(x.size()); ++i) {
    double sum = 0;
    int n = 0;
    for (int k = std::max(0, i - half); k <= std::min<int>(x.size() - 1, i + half); ++k, ++n) sum += x[k];
    out[i] = sum / n;
  }
  return out;
}

int argmin_in(const std::vector<double>& x, int centre, int half) {
  int best = std::max(0, centre - half);
  for (int k = best; k <= std::min<int>(x.size() - 1, centre + half); ++k)
    if (x[k] < x[best]) best = k;
  return best;
}

const SynthDance& default_dance() {
  static const SynthDance dance = synthesize_dance().value();
  return dance;
}

SynthDance noiseless(double fps = 60) {
  SynthOptions o;
  o.marker_noise_m = 0;
  o.fps = fps;
  o.music = false;
  return synthesize_dance(o).value();
}

TEST(SynthesizeDance, DefaultDemoHasEightPerformersOfThirtyThreeMarkers) {
  const SynthDance& d = default_dance();
  ASSERT_EQ(d.performers.size(), 8u);
  const int frames = d.performers[0].frame_count();
  // 4 lead-in + 64 dance + 4 tail beats at ~102 BPM plus the first beat's 0.5 s and a second after the last
  // beat.
  EXPECT_GT(d.performers[0].duration_s(), 40.0);
  EXPECT_LT(d.performers[0].duration_s(), 46.0);
  for (size_t p = 0; p < d.performers.size(); ++p) {
    const Take& t = d.performers[p];
    EXPECT_EQ(t.frame_count(), frames);
    EXPECT_EQ(t.positions.cols(), 99);
    EXPECT_EQ(t.fps, 60);
    EXPECT_EQ(t.format, "synth");
    EXPECT_EQ(t.subject, "Performer " + std::to_string(p + 1));
    ASSERT_EQ(t.labels.size(), 33u);
    for (int m = 0; m < 33; ++m) EXPECT_EQ(t.labels[m], body_model().markers[m].name);
    EXPECT_TRUE((t.valid == 1).all());
    EXPECT_TRUE(t.positions.allFinite());
  }
  EXPECT_EQ(d.beats.source, BeatSource::kSynth);
  EXPECT_EQ(d.beats.times_s.size(), 73u);
  EXPECT_EQ(d.music.sample_rate, 44100);
  EXPECT_NEAR(d.music.duration_s(), d.performers[0].duration_s(), 0.01);
}

TEST(SynthesizeDance, SameSeedGivesIdenticalOutputAndAnotherSeedDoesNot) {
  SynthOptions o;
  o.performers = 3;
  o.cycles = 2;
  const SynthDance a = synthesize_dance(o).value();
  const SynthDance b = synthesize_dance(o).value();
  for (int p = 0; p < 3; ++p) EXPECT_TRUE(a.performers[p].positions == b.performers[p].positions) << p;
  EXPECT_EQ(a.music.samples, b.music.samples);
  EXPECT_EQ(truth_json(a), truth_json(b));
  o.seed = 2;
  const SynthDance c = synthesize_dance(o).value();
  for (int p = 0; p < 3; ++p) {
    EXPECT_GT((a.performers[p].positions - c.performers[p].positions).cwiseAbs().maxCoeff(), 0.01) << p;
    EXPECT_NE(a.truth.performers[p].style.body.height_scale, c.truth.performers[p].style.body.height_scale);
  }
  EXPECT_NE(a.music.samples, c.music.samples);
}

TEST(SynthesizeDance, LimbLengthsStayThoseOfEachPerformersBody) {
  const SynthDance d = noiseless();
  const BodyModel& model = body_model();
  for (size_t p = 0; p < d.performers.size(); ++p) {
    const MatrixRX x = d.performers[p].positions.cast<double>();
    const BodyShape shape = body_shape(d.truth.performers[p].style.body);
    for (int m = 0; m < kBodyMarkerCount; ++m) {
      const int parent = model.markers[m].parent;
      double lo = 1e9, hi = -1e9;
      for (int f = 0; f < x.rows(); ++f) {
        Eigen::RowVector3d q;
        if (parent == kBodyCenter) {
          q.setZero();
          for (const char* w : {"LFWT", "RFWT", "LBWT", "RBWT"})
            q += x.block<1, 3>(f, 3 * model.index_of(w)) / 4;
        } else {
          q = x.block<1, 3>(f, 3 * parent);
        }
        const double len = (x.block<1, 3>(f, 3 * m) - q).norm();
        lo = std::min(lo, len);
        hi = std::max(hi, len);
      }
      ASSERT_LT(hi - lo, kFloatTakeM) << "performer " << p << " " << model.markers[m].name;
      ASSERT_NEAR(lo, shape.limb_lengths[m], kFloatTakeM)
          << "performer " << p << " " << model.markers[m].name;
    }
  }
  // With the default ~1 mm noise (0.58 mm per coordinate), the link lengths scatter by about 0.8 mm (two
  // noisy ends along the link), not more.
  const Take& noisy = default_dance().performers[0];
  const int knee = model.index_of("RKNE"), ankle = model.index_of("RANK");
  double sum = 0, sum2 = 0;
  for (int f = 0; f < noisy.frame_count(); ++f) {
    const double len =
        (noisy.positions.block<1, 3>(f, 3 * ankle) - noisy.positions.block<1, 3>(f, 3 * knee)).norm();
    sum += len;
    sum2 += len * len;
  }
  const double n = noisy.frame_count();
  const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  EXPECT_GT(sd, 0.0005);
  EXPECT_LT(sd, 0.0015);
}

// The keypose frames are where the whole body comes to rest: the minimum of the summed marker speed within
// 0.3 s, with the body moving in between (the segment's peak speed is min_ratio times the keyposes' speed).
// The body-centred speed (the method's local energy) is checked too when `local` is set.
void expect_keyposes_at_speed_minima(const SynthDance& d, int tolerance, int smooth_half, bool local,
                                     double min_ratio) {
  int worst = 0;
  for (size_t p = 0; p < d.performers.size(); ++p) {
    const Take& take = d.performers[p];
    const MatrixRX positions = take.positions.cast<double>();
    const auto speed = moving_average(body_speed(positions, take.fps), smooth_half);
    const auto local_speed =
        local ? body_speed(to_body_frame(positions, body_frames(positions)), take.fps) : speed;
    const PerformerTruth& truth = d.truth.performers[p];
    const int half = static_cast<int>(0.3 * take.fps);
    for (size_t j = 0; j < truth.keypose_frames.size(); ++j) {
      const int kf = truth.keypose_frames[j];
      const int off = std::abs(argmin_in(speed, kf, half) - kf);
      worst = std::max(worst, off);
      EXPECT_LE(off, tolerance) << "performer " << p << " keypose " << j;
      EXPECT_LE(std::abs(argmin_in(local_speed, kf, half) - kf), tolerance)
          << "performer " << p << " keypose " << j;
      if (j + 1 < truth.keypose_frames.size()) {
        const int next = truth.keypose_frames[j + 1];
        const double peak = *std::max_element(speed.begin() + kf, speed.begin() + next);
        EXPECT_GT(peak, min_ratio * std::max(speed[kf], speed[next]))
            << "performer " << p << " segment " << j;
      }
    }
  }
  ::testing::Test::RecordProperty("worst_offset_frames", worst);
}

TEST(SynthesizeDance, KeyposeFramesAreMinimaOfTheWholeBodySpeed) {
  expect_keyposes_at_speed_minima(noiseless(), 1, 0, true, 20);
}

// With ~1 mm marker noise the hold around a keypose (the ease's flat ends) is about as flat as the noise, so
// the minimum of the (0.1 s moving-average) speed lands near, not exactly on, the keypose: within 4 frames
// (67 ms; 3 measured). The body-centred speed is noisier still (the body axes come from noisy markers) and is
// checked without noise above.
TEST(SynthesizeDance, KeyposeFramesAreSpeedMinimaDespiteMarkerNoise) {
  expect_keyposes_at_speed_minima(default_dance(), 4, 6, false, 3.5);
}

TEST(SynthesizeDance, WorksAtTheViconRateOf120Fps) {
  const SynthDance d120 = noiseless(120);
  const SynthDance& d60 = default_dance();
  EXPECT_NEAR(d120.performers[0].frame_count(), 2 * d60.performers[0].frame_count(), 2);
  for (size_t j = 0; j < d60.truth.performers[3].keypose_frames.size(); ++j)
    EXPECT_NEAR(d120.truth.performers[3].keypose_frames[j], 2 * d60.truth.performers[3].keypose_frames[j], 1);
  expect_keyposes_at_speed_minima(d120, 2, 0, true, 20);
}

TEST(SynthesizeDance, BeatsFollowTheTempoDrift) {
  const BeatGrid& beats = default_dance().beats;
  const auto& t = beats.times_s;
  EXPECT_DOUBLE_EQ(t.front(), 0.5);
  EXPECT_NEAR(t[1] - t[0], 60.0 / 100, 1e-12);
  EXPECT_NEAR(t.back() - t[t.size() - 2], 60.0 / 104, 1e-12);
  for (size_t i = 2; i < t.size(); ++i) EXPECT_LT(t[i] - t[i - 1], t[i - 1] - t[i - 2]);
  EXPECT_GT(beats.tempo_bpm, 101.5);
  EXPECT_LT(beats.tempo_bpm, 102.5);
  EXPECT_EQ(beats.confidence, std::vector<double>(t.size(), 1.0));
}

TEST(SynthesizeDance, TruthSegmentsTileTheKeyposesAndTasksRepeatEveryCycle) {
  const SynthDance& d = default_dance();
  const SynthOptions& o = d.truth.options;
  const int n = o.keyposes_per_cycle;
  for (const PerformerTruth& t : d.truth.performers) {
    ASSERT_EQ(t.keypose_frames.size(), static_cast<size_t>(o.cycles * n + 1));
    ASSERT_EQ(t.segments.size(), static_cast<size_t>(o.cycles * n));
    ASSERT_EQ(t.cycle_start_frames.size(), static_cast<size_t>(o.cycles + 1));
    for (size_t j = 0; j < t.keypose_frames.size(); ++j) {
      if (j > 0) EXPECT_GT(t.keypose_frames[j], t.keypose_frames[j - 1]);
      EXPECT_EQ(t.keypose_ids[j], static_cast<int>(j % n));
      EXPECT_EQ(t.keypose_beats[j], o.lead_in_beats + static_cast<int>(j) * o.beats_per_keypose);
      // On its beat, early or late by the performer's lead/lag: within 30 ms.
      EXPECT_LE(std::abs(t.keypose_times_s[j] - d.beats.times_s[t.keypose_beats[j]]), 0.030 + 1e-12);
      EXPECT_EQ(t.keypose_frames[j], static_cast<int>(std::lround(t.keypose_times_s[j] * o.fps)));
    }
    for (size_t s = 0; s < t.segments.size(); ++s) {
      const SynthSegment& seg = t.segments[s];
      EXPECT_EQ(seg.start_frame, t.keypose_frames[s]);
      EXPECT_EQ(seg.end_frame, t.keypose_frames[s + 1]);
      if (s > 0) EXPECT_EQ(seg.start_frame, t.segments[s - 1].end_frame);
      EXPECT_EQ(seg.task, static_cast<int>(s % n));
      EXPECT_EQ(seg.cycle, static_cast<int>(s / n));
      EXPECT_EQ(seg.performer, t.performer);
    }
    for (int c = 0; c <= o.cycles; ++c) EXPECT_EQ(t.cycle_start_frames[c], t.keypose_frames[c * n]);
  }
}

TEST(SynthesizeDance, TruthJsonSaysWhatWasSynthesised) {
  const SynthDance& d = default_dance();
  const nlohmann::json j = truth_json(d);
  EXPECT_EQ(j["format"], "keypose-synth-truth");
  EXPECT_EQ(j["frame_count"], d.performers[0].frame_count());
  EXPECT_EQ(j["beats"]["times_s"].get<std::vector<double>>(), d.beats.times_s);
  EXPECT_EQ(j["beats"]["source"], "synth");
  EXPECT_EQ(j["markers"].size(), 33u);
  EXPECT_EQ(j["choreography"]["keyposes"].size(), 8u);
  EXPECT_EQ(j["choreography"]["keyposes"][0]["name"], "clap_front");
  ASSERT_EQ(j["performers"].size(), 8u);
  const auto& p5 = j["performers"][5];
  EXPECT_EQ(p5["subject"], "Performer 6");
  EXPECT_EQ(p5["file"], "performer-6.trc");
  EXPECT_EQ(p5["keyposes"]["frames"].get<std::vector<int>>(), d.truth.performers[5].keypose_frames);
  EXPECT_EQ(p5["segments"].size(), 32u);
  EXPECT_EQ(p5["segments"][9]["task"], 1);
  EXPECT_EQ(p5["segments"][9]["cycle"], 1);
  EXPECT_EQ(p5["segments"][9]["start_frame"], d.truth.performers[5].segments[9].start_frame);
  EXPECT_DOUBLE_EQ(p5["body"]["height_scale"].get<double>(), d.truth.performers[5].style.body.height_scale);
  EXPECT_EQ(j["options"]["seed"], "1");
}

TEST(SynthesizeDance, PerformersDifferInBodyTimingAndPath) {
  const SynthDance& d = default_dance();
  const BodyModel& model = body_model();
  for (size_t p = 0; p < d.performers.size(); ++p) {
    const PerformerStyle& s = d.truth.performers[p].style;
    EXPECT_GE(s.body.height_scale, 0.9);
    EXPECT_LE(s.body.height_scale, 1.1);
    EXPECT_LE(std::abs(s.timing_offset_s), 0.025);
    for (size_t q = 0; q < p; ++q) {
      const PerformerStyle& r = d.truth.performers[q].style;
      EXPECT_GT(
          std::abs(s.body.height_scale - r.body.height_scale) + std::abs(s.body.leg_ratio - r.body.leg_ratio),
          1e-3);
      EXPECT_NE(s.timing_offset_s, r.timing_offset_s);
    }
  }
  // The build, measured in the motion itself: each performer's mean link lengths are those of their own body
  // and differ from every other performer's by centimetres in total.
  std::vector<std::vector<double>> links(d.performers.size(), std::vector<double>(kBodyMarkerCount, 0.0));
  for (size_t p = 0; p < d.performers.size(); ++p) {
    const MatrixRX x = d.performers[p].positions.cast<double>();
    for (int m = 0; m < kBodyMarkerCount; ++m) {
      const int parent = model.markers[m].parent;
      if (parent == kBodyCenter) continue;
      for (int f = 0; f < x.rows(); ++f)
        links[p][m] += (x.block<1, 3>(f, 3 * m) - x.block<1, 3>(f, 3 * parent)).norm();
      links[p][m] /= x.rows();
    }
    const BodyShape shape = body_shape(d.truth.performers[p].style.body);
    for (int m = 0; m < kBodyMarkerCount; ++m)
      if (model.markers[m].parent != kBodyCenter)
        EXPECT_NEAR(links[p][m], shape.limb_lengths[m], 5e-4) << p << " " << m;
    for (size_t q = 0; q < p; ++q) {
      double total = 0;
      for (int m = 0; m < kBodyMarkerCount; ++m) total += std::abs(links[p][m] - links[q][m]);
      EXPECT_GT(total, 0.02) << p << " vs " << q;
    }
  }
  // Timing: the same keypose falls on different frames for some performers (lead/lag up to ±30 ms = ±2
  // frames).
  std::set<int> first_frames;
  for (const auto& t : d.truth.performers) first_frames.insert(t.keypose_frames[10]);
  EXPECT_GE(first_frames.size(), 2u);
  // Height: the tallest performer's head is higher than the shortest's in the ready pose.
  double lo = 9, hi = 0;
  for (const auto& t : d.performers) {
    const double z = t.positions(0, 3 * model.index_of("LFHD") + 2);
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  EXPECT_GT(hi - lo, 0.08);
}

TEST(SynthesizeDance, PerformersTravelAndTurnSoGlobalAndBodyFramesDiffer) {
  const Take& t = default_dance().performers[2];
  const BodyFrames frames = body_frames(t.positions);
  const int last = t.frame_count() - 1;
  const Eigen::Vector3d start = frames.origin.row(0).transpose(), end = frames.origin.row(last).transpose();
  EXPECT_GT((end - start).norm(), 2.0);  // about 4 m along a 2.5 m circle
  // The front axis (Y column of the rotation) turns by more than 45°.
  const Eigen::Vector3d y0(frames.rotation(0, 1), frames.rotation(0, 4), frames.rotation(0, 7));
  const Eigen::Vector3d y1(frames.rotation(last, 1), frames.rotation(last, 4), frames.rotation(last, 7));
  EXPECT_LT(y0.dot(y1), std::cos(3.14159265358979 / 4));
}

TEST(SynthesizeDance, OptionsOutOfRangeAreErrorsThatSayWhich) {
  SynthOptions o;
  o.performers = 0;
  auto r = synthesize_dance(o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(r.error().message.find("performers"), std::string::npos);
  o = {};
  o.fps = 0;
  EXPECT_FALSE(synthesize_dance(o).ok());
  o = {};
  o.keyposes_per_cycle = 40;
  EXPECT_FALSE(synthesize_dance(o).ok());
  o = {};
  o.start_bpm = std::nan("");
  EXPECT_FALSE(synthesize_dance(o).ok());
}

TEST(SynthesizeDance, OtherShapesOfDanceWork) {
  SynthOptions o;
  o.performers = 2;
  o.cycles = 1;
  o.keyposes_per_cycle = 12;
  o.beats_per_keypose = 1;
  o.lead_in_beats = 0;
  o.tail_beats = 0;
  o.marker_noise_m = 0;
  const SynthDance d = synthesize_dance(o).value();
  EXPECT_EQ(d.truth.performers[0].keypose_frames.size(), 13u);
  EXPECT_EQ(d.truth.choreography.keyposes[9].name, "reach_up_right_mirrored");
  EXPECT_EQ(d.beats.times_s.size(), 13u);
  EXPECT_TRUE(d.performers[1].positions.allFinite());
}

}  // namespace
}  // namespace keypose
