// Beat times from music (or from any strength curve, e.g. motion energy): the method's onset curve, its
// autocorrelation for the period, then beats placed along the curve so that slow tempo drift is followed; by
// default (kAutomatic) with the varying-tempo DP instead when the song's local tempo strays from its own.
#pragma once

#include <vector>

#include "core/result.h"
#include "core/rhythm/estimate_tempo.h"
#include "core/rhythm/measure_tempo_steadiness.h"
#include "core/rhythm/onset_strength.h"
#include "core/rhythm/track_beats_varying_tempo.h"
#include "core/types.h"

namespace keypose {

enum class BeatTracker {
  // Ellis (2007) dynamic programming: the beat sequence maximising onset strength at the beats minus
  // tightness · log²(interval / period) per interval. Follows gradual drift over a whole song.
  kDynamicProgramming,
  // The dissertation as written: phase from the cross-correlation of D with a pulse train of the period,
  // then each beat moved to the local maximum of D near its prediction (previous beat + period).
  kPulseTrain,
  // A DP over beat time × local interval (track_beats_varying_tempo.h, after Krebs, Böck & Widmer 2015): the
  // tempo may move from beat to beat. For rubato and expressive performances.
  kVaryingTempo,
  // The steady DP when the song keeps its tempo (measure_tempo_steadiness.h), else the varying one.
  kAutomatic,
};

struct BeatTrackOptions {
  OnsetStrengthOptions onset;  // track_beats only
  TempoOptions tempo;
  BeatTracker tracker = BeatTracker::kAutomatic;
  VaryingTempoOptions varying;        // kVaryingTempo and kAutomatic
  TempoSteadinessOptions steadiness;  // kAutomatic
  double tightness = 100;             // DP: weight of the period deviation; larger keeps the tempo steadier
  // Each beat moves to the local maximum of the raw curve within ± this · period (the method's refinement).
  // 0 by default: the DP already puts beats on peaks of the (lightly smoothed) curve, and measured ±8 % moved
  // GTZAN country's beats onto off-grid strums (F 0.944 -> 0.917).
  double refine_share = 0.0;
  double pulse_search_share = 0.1;  // kPulseTrain: the local maximum is searched within ± this · period
  double detrend_s = 1.0;  // the curve's moving mean over this window is removed (slow loudness changes)
  double latency_s =
      0.0;  // added to every beat time (the curve's own time origin, OnsetCurve::start_s, aside)
  // track_beats only: when the bass-band onsets (onset.low_band_max_hz) between the beats are this many times
  // stronger than on them, the grid is moved by half a period: loud off-beat hi-hats or strums must not take
  // the beat from the kick drum and the bass. 0 switches the check off.
  double offbeat_margin = 1.5;
  BeatSource source = BeatSource::kMusic;
};

// curve: #frames at curve_rate frames per second, frame t at t / curve_rate seconds (non-negative strength).
// Returns beats in seconds; tempo_bpm = 60 / median inter-beat interval; confidence in [0, 1] per beat =
// (1 − exp(−1.5 · onset near the beat / the median beat's)) · fit of its intervals to the period (±10 %; on a
// varying-tempo path to the median of the four intervals around it).
// Leading/trailing beats on silence are dropped. kNotEnoughData when the curve is silent/constant or shorter
// than two periods of tempo.min_bpm; kEmptyInput for no frames; kInvalidArgument for bad options or NaN.
Result<BeatGrid> track_beats_in_curve(const std::vector<double>& curve, double curve_rate,
                                      const BeatTrackOptions& options = {});

// As track_beats_in_curve on onset.values, plus the off-beat check on onset.low_band (when it has as many
// frames), in the curve's time base (frame t at onset.start_s + t / onset.frame_rate): for callers that keep
// the onset curve (the wasm binding shows it on the timeline).
Result<BeatGrid> track_beats(const OnsetCurve& onset, const BeatTrackOptions& options = {});

// onset_strength(audio, options.onset), then track_beats(onset, options).
Result<BeatGrid> track_beats(const AudioSignal& audio, const BeatTrackOptions& options = {});

}  // namespace keypose
