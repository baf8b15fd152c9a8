// Beat grids the user corrected (dragged, added, deleted or tapped), kept in localStorage per piece of music, so
// that a reload, or opening the same music again, brings the corrected grid back instead of the tracked one.
const PREFIX = 'keypose-studio.beats.v1.';

/**
 * A key for a piece of music from its name, rate, length and a coarse checksum of its samples.
 * @param {{name: string, sampleRate: number, samples: Float32Array}} music
 */
export function musicKey({ name, sampleRate, samples }) {
  let sum = 0;
  const step = Math.max(1, Math.floor(samples.length / 4096));
  for (let i = 0; i < samples.length; i += step) sum += Math.round(samples[i] * 1e4);
  return `${name}|${sampleRate}|${samples.length}|${sum}`;
}

/**
 * @param {string} key
 * @param {Storage} [storage]
 * @returns {{times: number[], source: string} | null}
 */
export function loadEditedBeats(key, storage = localStorage) {
  try {
    const stored = JSON.parse(storage.getItem(PREFIX + key) ?? 'null');
    if (!stored || !Array.isArray(stored.times) || !stored.times.every(Number.isFinite)) return null;
    return stored;
  } catch {
    return null;
  }
}

/**
 * Returns false when the browser refused to store it (the grid still applies until the page closes).
 * @param {string} key @param {import('../core/boundary').BeatGrid} grid @param {Storage} [storage]
 */
export function saveEditedBeats(key, grid, storage = localStorage) {
  try {
    storage.setItem(PREFIX + key, JSON.stringify({ times: Array.from(grid.times), source: grid.source, savedAt: Date.now() }));
    return true;
  } catch {
    return false;
  }
}

/** @param {string} key @param {Storage} [storage] */
export function forgetEditedBeats(key, storage = localStorage) {
  try { storage.removeItem(PREFIX + key); } catch { /* nothing stored */ }
}
