// A take's keyposes as CSV (one row per keypose) and as JSON (with the beats and the options that made them).
// Beats are numbered as on the sheet (count-label.js): 1-based, with the dancers' bar and count.
import { beatNumber, countOf } from '../beats/count-label.js';

/**
 * @typedef {import('../app-state.js').Take} Take
 * @typedef {import('../app-state.js').KeyposeAnalysis} KeyposeAnalysis
 * @typedef {import('../app-state.js').Counts} Counts
 * @typedef {import('../core/boundary').BeatGrid} BeatGrid
 */

/** @param {unknown} value */
function csvField(value) {
  const text = String(value);
  return /[",\n\r]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

/**
 * @param {Take} take
 * @param {KeyposeAnalysis} analysis
 * @param {BeatGrid | null} beats
 * @param {Counts | null} counts
 */
function rows(take, analysis, beats, counts) {
  const { energy, keyposes } = analysis;
  return keyposes.map((k, i) => {
    const counted = countOf(counts, beats, k.beat);
    return {
      index: i + 1,
      frame: k.frame,
      time_s: Number((k.frame / energy.fps).toFixed(4)),
      beat: beatNumber(k),
      bar: counted?.bar ?? null,
      count: counted?.count ?? null,
      beat_time_s: beats && beats.times[k.beat] !== undefined ? Number(beats.times[k.beat].toFixed(4)) : null,
      source: k.source,
      energy_global: Number(energy.global[k.frame].toFixed(4)),
      energy_local: Number(energy.local[k.frame].toFixed(4)),
    };
  });
}

/**
 * @param {Take} take
 * @param {KeyposeAnalysis} analysis
 * @param {BeatGrid | null} beats
 * @param {Counts | null} [counts]
 */
export function keyposesCsv(take, analysis, beats, counts = null) {
  const table = rows(take, analysis, beats, counts);
  const header = ['performer', 'index', 'frame', 'time_s', 'beat', 'bar', 'count', 'beat_time_s', 'source', 'energy_global', 'energy_local'];
  const lines = table.map((r) => [take.name, ...header.slice(1).map((h) => /** @type {Record<string, unknown>} */ (r)[h] ?? '')].map(csvField).join(','));
  return [header.join(','), ...lines].join('\n') + '\n';
}

/**
 * @param {Take} take
 * @param {KeyposeAnalysis} analysis
 * @param {BeatGrid | null} beats
 * @param {import('../core/boundary').KeyposeOptions} options
 * @param {Counts | null} [counts]
 */
export function keyposesJson(take, analysis, beats, options, counts = null) {
  const counted = counts && counts.beats === beats ? counts : null;
  return JSON.stringify({
    performer: take.name,
    file: take.fileName ?? null,
    fps: analysis.energy.fps,
    frame_count: take.frameCount,
    options,
    beats: {
      tempo_bpm: beats?.tempoBpm ?? null,
      source: beats?.source ?? null,
      times_s: Array.from(beats?.times ?? []),
      meter: counted ? { beats_per_bar: counted.meter.beatsPerBar, downbeat_phase: counted.meter.downbeatPhase, chosen: counted.meter.chosen } : null,
      bars: counted ? Array.from(counted.bars) : null,
      counts: counted ? Array.from(counted.counts) : null,
    },
    keyposes: rows(take, analysis, beats, counts),
  }, null, 2);
}
