// The meter (beats per bar and downbeat) on real music, with the tracker's beats: the annotated files of
// beats/ (the Ballroom waltz and bayesbeat's guitar in 3/4, GTZAN country in 4/4, the guitar in 2/4; their
// .beats give each beat's place in the bar) and the whole dance-with-melody songs (waltz 3/4; cha-cha, rumba
// and tango counted in four), and on the dancers' motion of the same takes. A downbeat counts as found when
// the tracked beat within 70 ms of an annotated downbeat is counted 1.
//
// Measured (defaults): waltz 3 (confidence 0.67, downbeats 1.00), guitar 3/4 3 (0.55, downbeats 1.00),
// GTZAN country 4 (0.87; downbeats 0.00: its strong beats alternate, and count 1 falls on the annotation's 3;
// as 2/4 it would find 0.82), guitar 2/4 4 (0.11: no accent pattern, downbeats 0.00). Songs: waltzes W_1,
// W_3, W_5, W_14 3 (0.72-0.93), W_11 4 (0.18: nearly a tie, 4's contrast 0.82 against 3's 0.67; its first
// 60 s alone give 3); every cha-cha, rumba and the tango 4 (0.69-0.99): 14 of 15. The demo's synthesised
// music 4 with count 1 on the synthesiser's bar starts. Motion: 11 of the 11 takes whose beats the motion
// gives (W_1, W_11, W_14, R_2 give none) are counted as their music.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "beat_audio_for_tests.h"
#include "core/body/prepare_body_motion.h"
#include "core/io/read_take.h"
#include "core/keypose/compute_energy.h"
#include "core/rhythm/beats_from_motion.h"
#include "core/rhythm/count_beats.h"
#include "core/rhythm/estimate_meter.h"
#include "core/rhythm/meter_from_motion.h"
#include "core/rhythm/track_beats.h"
#include "core/synth/synthesize_dance.h"
#include "support/test_data.h"
#include "wav_for_tests.h"

namespace keypose {
namespace {

// "<time> <beat-in-bar>" per line (the beat_this and bayesbeat annotation format): the downbeats' times.
std::vector<double> read_downbeats(const std::string& path) {
  const auto bytes = testing::read_bytes(path);
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  std::vector<double> out;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    double t = 0, position = 0;
    if (fields >> t >> position && position == 1) out.push_back(t);
  }
  return out;
}

AudioSignal decode(const std::string& path) {
  const bool is_wav = path.size() > 4 && path.compare(path.size() - 4, 4, ".wav") == 0;
  return is_wav ? testing::decode_wav_for_tests(testing::read_bytes(path))
                : testing::decode_with_sndfile(path);
}

std::string candidates_text(const Meter& meter) {
  std::string out;
  char entry[48];
  for (const MeterCandidate& c : meter.candidates) {
    std::snprintf(entry, sizeof entry, " %d@%d:%.2f", c.beats_per_bar, c.downbeat_phase + 1, c.contrast);
    out += entry;
  }
  return out;
}

// Share of `downbeats` whose tracked beat (within 70 ms) is counted 1; -1 without downbeats.
double downbeat_accuracy(const std::vector<double>& beats, const Meter& meter,
                         const std::vector<double>& downbeats) {
  if (downbeats.empty()) return -1;
  const auto counts = count_beats(static_cast<int>(beats.size()), meter.beats_per_bar, meter.downbeat_phase);
  int matched = 0, hit = 0;
  for (double d : downbeats)
    for (size_t i = 0; i < beats.size(); ++i)
      if (std::abs(beats[i] - d) <= 0.07) {
        ++matched;
        hit += counts->counts[i] == 1;
        break;
      }
  return matched ? static_cast<double>(hit) / matched : 0;
}

struct Measured {
  Meter meter;
  double downbeats = -1;
};

Measured measure(const std::string& name, const AudioSignal& audio,
                 const std::vector<double>& downbeats = {}) {
  Measured out;
  auto onset = onset_strength(audio);
  EXPECT_TRUE(onset.ok()) << name;
  if (!onset.ok()) return out;
  auto grid = track_beats(*onset);
  EXPECT_TRUE(grid.ok()) << name;
  if (!grid.ok()) return out;
  auto meter = estimate_meter(*onset, grid->times_s);
  EXPECT_TRUE(meter.ok()) << name << ": " << (meter.ok() ? "" : meter.error().message);
  if (!meter.ok()) return out;
  out.meter = *meter;
  out.downbeats = downbeat_accuracy(grid->times_s, *meter, downbeats);
  std::printf(
      "%-22s meter %d, first downbeat beat %d, confidence %.2f, downbeats found %5.2f | contrasts%s\n",
      name.c_str(), meter->beats_per_bar, meter->downbeat_phase + 1, meter->confidence, out.downbeats,
      candidates_text(*meter).c_str());
  return out;
}

Measured measure_annotated(const std::string& audio_path) {
  const std::string beats = audio_path.substr(0, audio_path.find_last_of('.')) + ".beats";
  return measure(audio_path.substr(audio_path.find_last_of('/') + 1), decode(audio_path),
                 read_downbeats(beats));
}

TEST(MeterReal, BallroomWaltzIsThreeWithItsDownbeatsPin) {
  KEYPOSE_REQUIRE_FILE(wav, "beats/ballroom_Waltz_Media-105901.wav");
  const Measured m = measure_annotated(wav);
  EXPECT_EQ(m.meter.beats_per_bar, 3);
  EXPECT_GE(m.downbeats, 0.95);        // measured 1.00
  EXPECT_GE(m.meter.confidence, 0.5);  // measured 0.67
}

TEST(MeterReal, GuitarTripleIsThreeWithItsDownbeatsPin) {
  KEYPOSE_REQUIRE_SNDFILE();
  KEYPOSE_REQUIRE_FILE(flac, "beats/bayesbeat/guitar_triple.flac");
  const Measured m = measure_annotated(flac);
  EXPECT_EQ(m.meter.beats_per_bar, 3);
  EXPECT_GE(m.downbeats, 0.95);  // measured 1.00
}

// Duple music is counted in fours; which of the two strong beats is 1 the bass does not tell here (measured
// downbeats 0.00 for both: pinned, so that an improvement shows).
TEST(MeterReal, DupleMusicIsCountedInFoursPin) {
  KEYPOSE_REQUIRE_SNDFILE();
  KEYPOSE_REQUIRE_FILE(country, "beats/gtzan_country.00000.wav");
  KEYPOSE_REQUIRE_FILE(duple, "beats/bayesbeat/guitar_duple.flac");
  const Measured c = measure_annotated(country);
  EXPECT_EQ(c.meter.beats_per_bar, 4);
  EXPECT_GE(c.meter.confidence, 0.7);  // measured 0.87: clearly not triple
  const Measured d = measure_annotated(duple);
  EXPECT_EQ(d.meter.beats_per_bar, 4);
  EXPECT_LT(d.meter.confidence, 0.3);  // measured 0.11: nothing stands out
}

TEST(MeterReal, DanceWithMelodySongsAreCountedAsTheirDancesPin) {
  KEYPOSE_REQUIRE_SNDFILE();
  KEYPOSE_REQUIRE_FILE(any_song, "dance-with-melody/DANCE_W_1/audio.mp3");
  int songs = 0, right = 0;
  for (const char* song : {"W_1", "W_3", "W_5", "W_11", "W_14", "C_2", "C_4", "C_6", "C_7", "C_8", "R_2",
                           "R_3", "R_4", "R_5", "T_5"}) {
    const std::string path =
        testing::data_path(std::string("dance-with-melody/DANCE_") + song + "/audio.mp3");
    if (path.empty()) continue;
    const Measured m = measure(song, decode(path));
    ++songs;
    right += m.meter.beats_per_bar == (song[0] == 'W' ? 3 : 4);
  }
  std::printf("dance-with-melody songs counted as their dance: %d of %d\n", right, songs);
  EXPECT_GE(right, songs - 1);  // measured 14 of 15 (W_11 is taken for 4 at confidence 0.18)
}

TEST(MeterReal, DancersMotionIsCountedAsItsMusicPin) {
  KEYPOSE_REQUIRE_FILE(any_take, "dance-with-melody/DANCE_W_3/skeletons.json");
  int takes = 0, right = 0;
  for (const char* song : {"W_1", "W_3", "W_5", "W_11", "W_14", "C_2", "C_4", "C_6", "C_7", "C_8", "R_2",
                           "R_3", "R_4", "R_5", "T_5"}) {
    const std::string path =
        testing::data_path(std::string("dance-with-melody/DANCE_") + song + "/skeletons.json");
    if (path.empty()) continue;
    auto take = read_take(testing::read_bytes(path), path);
    ASSERT_TRUE(take.ok()) << song << ": " << take.error().message;
    auto motion = prepare_body_motion(*take);
    ASSERT_TRUE(motion.ok()) << song << ": " << motion.error().message;
    auto energy = compute_energy(*motion);
    ASSERT_TRUE(energy.ok()) << song;
    auto grid = beats_from_motion(*energy);
    if (!grid.ok()) {  // a motion without a periodicity the tracker can use: no beats, no meter
      std::printf("%-5s motion: no beats (%s)\n", song, grid.error().message.c_str());
      continue;
    }
    auto meter = meter_from_motion(*energy, grid->times_s);
    ASSERT_TRUE(meter.ok()) << song << ": " << meter.error().message;
    std::printf("%-5s motion: meter %d, confidence %.2f | contrasts%s\n", song, meter->beats_per_bar,
                meter->confidence, candidates_text(*meter).c_str());
    ++takes;
    right += meter->beats_per_bar == (song[0] == 'W' ? 3 : 4);
  }
  std::printf("dance-with-melody motions counted as their dance: %d of %d\n", right, takes);
  ASSERT_GT(takes, 0);
  EXPECT_GE(right, takes - 1);  // measured 11 of 11
}

// The demo's music accents its bars (the bass's root on each bar's first beat): four, count 1 on the
// synthesiser's bar starts (its beats 0, 4, 8, ...).
TEST(MeterReal, DemoMusicIsFourWithTheSynthesisersBarsPin) {
  auto dance = synthesize_dance(SynthOptions{});
  ASSERT_TRUE(dance.ok()) << dance.error().message;
  auto onset = onset_strength(dance->music);
  ASSERT_TRUE(onset.ok());
  auto grid = track_beats(*onset);
  ASSERT_TRUE(grid.ok());
  auto meter = estimate_meter(*onset, grid->times_s);
  ASSERT_TRUE(meter.ok());
  std::vector<double> bar_starts;
  for (size_t i = 0; i < dance->beats.times_s.size(); i += 4) bar_starts.push_back(dance->beats.times_s[i]);
  const double found = downbeat_accuracy(grid->times_s, *meter, bar_starts);
  std::printf(
      "demo: meter %d, first downbeat beat %d, confidence %.2f, bar starts found %.2f | contrasts%s\n",
      meter->beats_per_bar, meter->downbeat_phase + 1, meter->confidence, found,
      candidates_text(*meter).c_str());
  EXPECT_EQ(meter->beats_per_bar, 4);
  EXPECT_GE(found, 0.95);
}

}  // namespace
}  // namespace keypose
