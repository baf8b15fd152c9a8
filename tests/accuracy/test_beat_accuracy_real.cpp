// Beat-tracking accuracy on real, human-annotated music (mir_eval scores), and the time it takes, with the
// default (automatic) tracker: the six development files of issue 17 and madmom's short clip.
// The FLAC guitar takes (bayesbeat) are decoded by libsndfile (beat_audio_for_tests.h).
#include <chrono>
#include <cstdio>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "beat_audio_for_tests.h"
#include "core/io/bytes.h"
#include "core/rhythm/beat_scores.h"
#include "core/rhythm/read_beat_annotations.h"
#include "core/rhythm/track_beats.h"
#include "support/test_data.h"
#include "wav_for_tests.h"

namespace keypose {
namespace {

struct Scored {
  BeatScores scores;
  TempoScores tempo;
  double tempo_bpm = 0;
  double ms = 0;
};

double read_bpm(const std::string& path) {
  const auto bytes = testing::read_bytes(path);
  return std::stod(std::string(bytes.begin(), bytes.end()));
}

Scored score_file(const std::string& wav, const std::string& beats, double reference_bpm,
                  const BeatScoreOptions& score_options = {}, const BeatTrackOptions& track_options = {}) {
  const bool is_wav = wav.size() > 4 && wav.compare(wav.size() - 4, 4, ".wav") == 0;
  const AudioSignal audio =
      is_wav ? testing::decode_wav_for_tests(testing::read_bytes(wav)) : testing::decode_with_sndfile(wav);
  EXPECT_GT(audio.samples.size(), 0u) << wav;
  const auto reference = read_beat_annotations(ByteView(testing::read_bytes(beats)).text());
  EXPECT_TRUE(reference.ok()) << beats;
  Scored out;
  const auto start = std::chrono::steady_clock::now();
  auto grid = track_beats(audio, track_options);
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(grid.ok()) << (grid.ok() ? "" : grid.error().message);
  if (!grid.ok() || !reference.ok()) return out;
  out.scores = beat_scores(*reference, grid->times_s, score_options);
  out.tempo_bpm = grid->tempo_bpm;
  out.tempo = tempo_scores(grid->tempo_bpm, reference_bpm);
  std::printf(
      "%-34s F %.3f  CMLt %.3f  AMLt %.3f  tempo %6.1f (ref %6.1f) acc1 %d acc2 %d  %5.1f ms for %.1f s\n",
      wav.substr(wav.find_last_of('/') + 1).c_str(), out.scores.f_measure, out.scores.cmlt, out.scores.amlt,
      out.tempo_bpm, reference_bpm, out.tempo.acc1, out.tempo.acc2, out.ms, audio.duration_s());
  return out;
}

// Measured (Release, defaults): waltz F 1.000 CMLt 1.000; GTZAN country F 0.958 CMLt 0.944; both tempos
// within 4 %. Before the log-power onsets and the gentler end trimming: waltz F 0.971, GTZAN 0.944. The
// bounds sit a little below, so a regression shows and noise does not. essentia.js 0.1.3 measured in the same
// browser run (tests/bench/bench-beats-browser.mjs): BeatTrackerDegara waltz 0.972, GTZAN 0.958;
// BeatTrackerMultiFeature 0.917, 0.958. GTZAN's one missed annotation is in its opening ritardando
// (4.5-6.9 s, intervals up to 0.81 s against 0.71 s after), where the grid takes four beats for three; its
// beat at 5.45 s is 151 ms after the annotation at 5.299 s. Without the onset lead (10 ms,
// OnsetStrengthOptions::lead_s) it was 141 ms after, inside continuity's 17.5 % of the 0.806 s interval by
// 0.6 ms: CMLt 0.972 then, 0.944 now, for the same wrong beat. GTZAN's last beat was 65 ms after its
// annotation (29.61 s) on a weak bump before the last-beat rule took the best end of a chain; it is now on
// the onset, 5 ms early.
TEST(BeatAccuracyReal, BallroomWaltz) {
  KEYPOSE_REQUIRE_FILE(wav, "beats/ballroom_Waltz_Media-105901.wav");
  KEYPOSE_REQUIRE_FILE(beats, "beats/ballroom_Waltz_Media-105901.beats");
  KEYPOSE_REQUIRE_FILE(bpm, "beats/ballroom_Waltz_Media-105901.bpm");
  const Scored s = score_file(wav, beats, read_bpm(bpm));
  EXPECT_GE(s.scores.f_measure, 0.98);
  EXPECT_GE(s.scores.cmlt, 0.97);
  EXPECT_GE(s.scores.amlt, 0.97);
  EXPECT_TRUE(s.tempo.acc1);
}

TEST(BeatAccuracyReal, GtzanCountry) {
  KEYPOSE_REQUIRE_FILE(wav, "beats/gtzan_country.00000.wav");
  KEYPOSE_REQUIRE_FILE(beats, "beats/gtzan_country.00000.beats");
  KEYPOSE_REQUIRE_FILE(bpm, "beats/gtzan_country.00000.bpm");
  const Scored s = score_file(wav, beats, read_bpm(bpm));
  EXPECT_GE(s.scores.f_measure, 0.95);
  EXPECT_GE(s.scores.cmlt, 0.94);
  EXPECT_TRUE(s.tempo.acc1);
}

// bayesbeat's guitar takes: 2/4 at 120 BPM and 3/4 at 140 BPM, played to a grid (SOURCE.txt). Measured:
// F 1.000 CMLt 1.000 on both, tempo within 1 %.
TEST(BeatAccuracyReal, GuitarDuple) {
  KEYPOSE_REQUIRE_SNDFILE();
  KEYPOSE_REQUIRE_FILE(flac, "beats/bayesbeat/guitar_duple.flac");
  KEYPOSE_REQUIRE_FILE(beats, "beats/bayesbeat/guitar_duple.beats");
  const Scored s = score_file(flac, beats, 120);
  EXPECT_GE(s.scores.f_measure, 0.98);
  EXPECT_GE(s.scores.cmlt, 0.98);
  EXPECT_TRUE(s.tempo.acc1);
}

TEST(BeatAccuracyReal, GuitarTriple) {
  KEYPOSE_REQUIRE_SNDFILE();
  KEYPOSE_REQUIRE_FILE(flac, "beats/bayesbeat/guitar_triple.flac");
  KEYPOSE_REQUIRE_FILE(beats, "beats/bayesbeat/guitar_triple.beats");
  const Scored s = score_file(flac, beats, 140);
  EXPECT_GE(s.scores.f_measure, 0.98);
  EXPECT_GE(s.scores.cmlt, 0.98);
  EXPECT_TRUE(s.tempo.acc1);
}

// Pop in 4/4 at 100 BPM (the TempoBeatDownbeat tutorial's easy example). Measured: F 1.000 CMLt 1.000, tempo
// 99.6; essentia.js 1.000 with both trackers. Without the onset lead it was F 0.984 CMLt 0.968: every beat
// came 17 ms early on average (9-31 ms), and mir_eval's 5 s trim dropped our beat at 4.998 s while keeping
// its annotation at 5.010 s. The 10 ms lead was measured on synthetic onsets of known time
// (test_track_beats.cpp), not on this file; any lead from 3 to 10 ms keeps all six files at least at
// essentia's best, 12 ms and more lose a waltz and a GTZAN beat (both about 60 ms late already).
TEST(BeatAccuracyReal, TbdPopSteady) {
  KEYPOSE_REQUIRE_SNDFILE();
  KEYPOSE_REQUIRE_FILE(flac, "beats/more/tbd_easy_example.flac");
  KEYPOSE_REQUIRE_FILE(beats, "beats/more/tbd_easy_example.beats");
  const Scored s = score_file(flac, beats, 100);
  EXPECT_GE(s.scores.f_measure, 0.99);
  EXPECT_GE(s.scores.cmlt, 0.98);
  EXPECT_TRUE(s.tempo.acc1);
}

// Solo piano with expressive tempo (the FMP notebooks' Chopin): intervals from 0.33 s to 1.2 s, the middle
// section annotated at twice the outer sections' pulse. Its local tempo leaves the song's (steadiness 0.46,
// below 0.5), so the automatic choice takes the varying-tempo DP. Measured: F 0.876 CMLt 0.868 (the steady
// DP F 0.539); essentia.js BeatTrackerMultiFeature 0.674, BeatTrackerDegara 0.467.
TEST(BeatAccuracyReal, FmpChopinRubato) {
  KEYPOSE_REQUIRE_FILE(wav, "beats/more/fmp_chopin.wav");
  KEYPOSE_REQUIRE_FILE(beats, "beats/more/fmp_chopin.beats");
  const Scored s = score_file(wav, beats, 157.9);
  EXPECT_GE(s.scores.f_measure, 0.85);
  BeatTrackOptions steady;
  steady.tracker = BeatTracker::kDynamicProgramming;
  const Scored fixed = score_file(wav, beats, 157.9, {}, steady);
  EXPECT_LT(fixed.scores.f_measure, s.scores.f_measure - 0.2);  // what the varying DP is for
}

TEST(BeatAccuracyReal, MeanFOverTheSixDevelopmentFilesReachesTheIssuesTarget) {
  KEYPOSE_REQUIRE_SNDFILE();
  KEYPOSE_REQUIRE_FILE(waltz, "beats/ballroom_Waltz_Media-105901.wav");
  KEYPOSE_REQUIRE_FILE(country, "beats/gtzan_country.00000.wav");
  KEYPOSE_REQUIRE_FILE(duple, "beats/bayesbeat/guitar_duple.flac");
  KEYPOSE_REQUIRE_FILE(triple, "beats/bayesbeat/guitar_triple.flac");
  KEYPOSE_REQUIRE_FILE(pop, "beats/more/tbd_easy_example.flac");
  KEYPOSE_REQUIRE_FILE(piano, "beats/more/fmp_chopin.wav");
  double sum = 0;
  for (const auto& [audio, bpm] : {std::pair{waltz, 84.0},
                                   {country, 85.53},
                                   {duple, 120.0},
                                   {triple, 140.0},
                                   {pop, 100.0},
                                   {piano, 157.9}})
    sum += score_file(audio, audio.substr(0, audio.find_last_of('.')) + ".beats", bpm).scores.f_measure;
  std::printf("mean F over the six files: %.3f\n", sum / 6);
  EXPECT_GE(sum / 6, 0.95);  // measured 0.972; the issue asks for 0.9
}

// madmom's sample is 2.8 s: every beat is before mir_eval's 5 s, so it is scored without trimming. The clip's
// onsets come every 0.52 s (115 BPM) while the 4 annotated beats are 0.69 s apart (87.5 BPM): the tempo is
// 4/3 of the annotated one and only the first and last annotated beats are hit. Pinned as measured (F 0.4;
// the clip is shorter than the steadiness windows, so the steady DP tracks it), so a change shows.
TEST(BeatAccuracyReal, MadmomSampleShortClipPin) {
  KEYPOSE_REQUIRE_FILE(wav, "beats/madmom/sample.wav");
  KEYPOSE_REQUIRE_FILE(beats, "beats/madmom/sample.beats");
  BeatScoreOptions all;
  all.min_beat_time_s = 0;
  const Scored s = score_file(wav, beats, 87.5, all);
  std::printf("madmom sample pin: F %.3f, tempo %.1f BPM (annotated 87.5)\n", s.scores.f_measure,
              s.tempo_bpm);
  EXPECT_NEAR(s.scores.f_measure, 0.4, 0.05);
  EXPECT_NEAR(s.tempo_bpm / 87.5, 4.0 / 3, 0.05);
}

}  // namespace
}  // namespace keypose
