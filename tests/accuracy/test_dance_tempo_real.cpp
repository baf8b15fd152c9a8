// The tracker's tempo on the dance-with-melody songs against the tempo their dances imply. The songs have no
// beat annotations; ChoreoNet's choreography/<T>.json gives, for the same dance ids, the figures danced over
// the music span [start_pos, end_pos] (25 fps frames) and how many beats each lasts, so
// implied BPM = 60 · Σ beats / span (see dance-with-melody/SOURCE.txt; its motion spectra confirm it).
// Scored like mir_eval's tempo: within 4 % (acc1), or of a metrical multiple ×2, ×3, ½, ⅓ (acc2).
// Measured (defaults, danced span only): waltz 5 of 5 and rumba R_2, R_3, R_5 agree within 1.5 %; cha-cha
// C_2 and C_6 agree. C_4 (implied 138.9), C_7 (98.4), C_8 (141.0) and R_4 (93.2) are tracked at 124-125 BPM,
// no metrical multiple of the implied tempo (x0.88-1.33), and the tracker without its prior finds the same
// period (62 BPM, half of it), so the music itself has it. 124 BPM is the usual competition tempo of a
// cha-cha (30-32 bars of 4 a minute), while 98 and 141 are not: the figure counts of these sequences may not
// fit their music. Which one is right was not checked by ear. Pinned as measured, so a change shows. With the
// automatic tracker every song keeps the steady DP (steadiness 0.545-1.00 against the threshold 0.5; below
// it, W_14 was tracked at 1.5 and R_4 at 2 times the implied tempo by the varying DP).
#include <cstdio>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "beat_audio_for_tests.h"
#include "core/rhythm/beat_scores.h"
#include "core/rhythm/track_beats.h"
#include "support/test_data.h"

namespace keypose {
namespace {

struct Implied {
  double bpm = 0, start_s = 0, end_s = 0;
};

std::map<std::string, Implied> implied_tempi() {
  std::map<std::string, Implied> out;
  for (const char* dance : {"C", "R", "T", "W"}) {
    const std::string path = testing::data_path(std::string("choreonet/choreography/") + dance + ".json");
    if (path.empty()) continue;
    const auto bytes = testing::read_bytes(path);
    for (const auto& entry : nlohmann::json::parse(bytes.begin(), bytes.end())) {
      double beats = 0;
      for (const auto& d : entry.at("durations")) beats += d.get<double>();
      Implied t;
      t.start_s = entry.at("start_pos").get<double>() / 25;
      t.end_s = entry.at("end_pos").get<double>() / 25;
      t.bpm = 60 * beats / (t.end_s - t.start_s);
      out[entry.at("name").get<std::string>()] = t;
    }
  }
  return out;
}

struct Agreement {
  int sequences = 0, acc1 = 0, acc2 = 0;
};

// Tracks the danced span of each song of `dance` (C, R, T, W) and counts the tempo agreements.
Agreement agreement_for(const std::string& dance) {
  const auto implied = implied_tempi();
  Agreement a;
  for (const auto& [name, tempo] : implied) {
    if (name.rfind("DANCE_" + dance + "_", 0) != 0) continue;
    // T_5's counts imply 281 BPM, which no tango has (SOURCE.txt): not a reference.
    if (name == "DANCE_T_5") continue;
    const std::string mp3 = testing::data_path("dance-with-melody/" + name + "/audio.mp3");
    if (mp3.empty()) continue;
    const AudioSignal audio = testing::decode_with_sndfile(mp3, tempo.start_s, tempo.end_s - tempo.start_s);
    EXPECT_GT(audio.duration_s(), 10) << mp3 << ": not decoded";
    if (audio.duration_s() <= 10) continue;
    const auto grid = track_beats(audio);
    EXPECT_TRUE(grid.ok()) << name << ": " << (grid.ok() ? "" : grid.error().message);
    if (!grid.ok()) continue;
    const TempoScores s = tempo_scores(grid->tempo_bpm, tempo.bpm);
    std::printf("%-12s implied %6.1f BPM, tracked %6.1f (x%.3f)  acc1 %d acc2 %d\n", name.c_str(), tempo.bpm,
                grid->tempo_bpm, grid->tempo_bpm / tempo.bpm, s.acc1, s.acc2);
    ++a.sequences;
    a.acc1 += s.acc1;
    a.acc2 += s.acc2;
  }
  return a;
}

#define KEYPOSE_REQUIRE_DANCE_DATA()                                       \
  KEYPOSE_REQUIRE_FILE(choreography, "choreonet/choreography/W.json");     \
  KEYPOSE_REQUIRE_FILE(any_song, "dance-with-melody/DANCE_W_1/audio.mp3"); \
  KEYPOSE_REQUIRE_SNDFILE();

TEST(DanceTempoReal, ChaChaSongs) {
  KEYPOSE_REQUIRE_DANCE_DATA();
  const Agreement a = agreement_for("C");
  ASSERT_GT(a.sequences, 0);
  EXPECT_GE(a.acc1, a.sequences - 3) << a.acc1 << " of " << a.sequences;  // C_4, C_7, C_8 disagree
}

TEST(DanceTempoReal, RumbaSongs) {
  KEYPOSE_REQUIRE_DANCE_DATA();
  const Agreement a = agreement_for("R");
  ASSERT_GT(a.sequences, 0);
  EXPECT_GE(a.acc1, a.sequences - 1) << a.acc1 << " of " << a.sequences;  // R_4 disagrees
}

TEST(DanceTempoReal, WaltzSongs) {
  KEYPOSE_REQUIRE_DANCE_DATA();
  const Agreement a = agreement_for("W");
  ASSERT_GT(a.sequences, 0);
  EXPECT_GE(a.acc1, a.sequences) << a.acc1 << " of " << a.sequences;  // every waltz agrees
}

}  // namespace
}  // namespace keypose
