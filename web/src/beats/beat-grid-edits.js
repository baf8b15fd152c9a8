// Corrections to a beat grid, as pure functions: each takes a grid and returns a new one (source 'edited'),
// beats kept in increasing order. A grid is {times: Float64Array, confidence: Float64Array, tempoBpm, source}.

/**
 * @typedef {import('../core/boundary').BeatGrid} BeatGrid
 * @typedef {[number, number]} TimeAndConfidence
 */

/**
 * The tempo a grid implies: 60 / the median interval between its beats (0 with fewer than two beats).
 * @param {ArrayLike<number>} times
 */
export function tempoOf(times) {
  if (times.length < 2) return 0;
  const intervals = [];
  for (let i = 1; i < times.length; i++) intervals.push(times[i] - times[i - 1]);
  intervals.sort((a, b) => a - b);
  const median = intervals[Math.floor(intervals.length / 2)];
  return median > 0 ? 60 / median : 0;
}

/** @param {TimeAndConfidence[]} pairs @param {string} source @returns {BeatGrid} */
function gridFrom(pairs, source) {
  pairs.sort((a, b) => a[0] - b[0]);
  const times = Float64Array.from(pairs, (p) => p[0]);
  return { times, confidence: Float64Array.from(pairs, (p) => p[1]), tempoBpm: tempoOf(times), source };
}

/** @param {BeatGrid} grid @returns {TimeAndConfidence[]} */
function pairsOf(grid) {
  return Array.from(grid.times, (t, i) => /** @type {TimeAndConfidence} */ ([t, grid.confidence?.[i] ?? 1]));
}

/**
 * The index of the beat nearest to `seconds` if it is within `tolerance` seconds, else -1.
 * @param {BeatGrid} grid
 * @param {number} seconds
 * @param {number} tolerance
 */
export function nearestBeat(grid, seconds, tolerance) {
  let best = -1;
  for (let i = 0; i < grid.times.length; i++) {
    const d = Math.abs(grid.times[i] - seconds);
    if (d <= tolerance && (best < 0 || d < Math.abs(grid.times[best] - seconds))) best = i;
  }
  return best;
}

/**
 * Moves beat `index` to `seconds`, kept strictly between its neighbours (a beat never jumps over another).
 * @param {BeatGrid} grid
 * @param {number} index
 * @param {number} seconds
 */
export function moveBeat(grid, index, seconds) {
  const pairs = pairsOf(grid);
  const gap = 0.02;
  const low = index > 0 ? pairs[index - 1][0] + gap : 0;
  const high = index < pairs.length - 1 ? pairs[index + 1][0] - gap : Infinity;
  pairs[index] = [Math.min(high, Math.max(low, seconds)), 1];
  return gridFrom(pairs, 'edited');
}

/** @param {BeatGrid} grid @param {number} seconds */
export function addBeat(grid, seconds) {
  return gridFrom([...pairsOf(grid), [Math.max(0, seconds), 1]], 'edited');
}

/** @param {BeatGrid} grid @param {number} index */
export function removeBeat(grid, index) {
  return gridFrom(pairsOf(grid).filter((_, i) => i !== index), 'edited');
}

/**
 * Tapped beats replace the grid where the user tapped: every beat within half a tap interval of the tapped span
 * goes, the taps come in. Fewer than four taps say nothing about a tempo and change nothing (null).
 * @param {BeatGrid | null} grid
 * @param {number[]} taps seconds
 */
export function applyTaps(grid, taps) {
  if (taps.length < 4) return null;
  const sorted = [...taps].sort((a, b) => a - b);
  const half = 30 / tempoOf(Float64Array.from(sorted));
  const from = sorted[0] - half;
  const to = sorted[sorted.length - 1] + half;
  const kept = grid ? pairsOf(grid).filter(([t]) => t < from || t > to) : [];
  return gridFrom([...kept, ...sorted.map((t) => /** @type {TimeAndConfidence} */ ([t, 1]))], 'tapped');
}
