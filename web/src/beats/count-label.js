// One rule for every place that names a beat as the dancers count it (the strip, the timeline, the sheet, the
// CSV and JSON): a keypose's beat is its nearest beat (Keypose.beat, the core's index), shown 1-based, and its
// bar and count are that beat's in state.counts.
import { t } from '../i18n/i18n.js';

/**
 * @typedef {import('../app-state.js').Counts} Counts
 * @typedef {import('../core/boundary').BeatGrid} BeatGrid
 */

/**
 * The 1-based number of a keypose's beat, as the sheet and the CSV print it.
 * @param {{beat: number}} keypose
 */
export function beatNumber(keypose) {
  return keypose.beat + 1;
}

/**
 * {bar, count} of beat `index` (0-based) when `counts` were made for `beats`, else null.
 * @param {Counts | null} counts
 * @param {BeatGrid | null} beats
 * @param {number} index
 */
export function countOf(counts, beats, index) {
  if (!counts || counts.beats !== beats || !(index >= 0 && index < counts.counts.length)) return null;
  return { bar: counts.bars[index], count: counts.counts[index] };
}

/**
 * "bar 5 · 1" in the current language, or '' when the beat is not counted.
 * @param {Counts | null} counts
 * @param {BeatGrid | null} beats
 * @param {number} index
 */
export function countLabel(counts, beats, index) {
  const c = countOf(counts, beats, index);
  return c ? t('counts:barCount', c) : '';
}
