// The meter the user chose (auto or 2, 3, 4 beats per bar, and the downbeat shifted by whole beats), kept in
// localStorage per piece of music as the beat corrections are (beat-edits-store.js), so that it comes back.
const PREFIX = 'keypose-studio.meter.v1.';

/** @typedef {{beatsPerBar: 'auto' | number, shift: number}} MeterChoice */

/** @type {Readonly<MeterChoice>} */
export const AUTO_METER = Object.freeze({ beatsPerBar: 'auto', shift: 0 });

/** @param {string} key @param {Storage} [storage] @returns {MeterChoice} */
export function loadMeterChoice(key, storage = localStorage) {
  try {
    const stored = JSON.parse(storage.getItem(PREFIX + key) ?? 'null');
    if (!stored || !Number.isInteger(stored.shift)) return AUTO_METER;
    if (stored.beatsPerBar !== 'auto' && ![2, 3, 4].includes(stored.beatsPerBar)) return AUTO_METER;
    return { beatsPerBar: stored.beatsPerBar, shift: stored.shift };
  } catch {
    return AUTO_METER;
  }
}

/**
 * Returns false when the browser refused to store it (the choice still applies until the page closes).
 * @param {string} key @param {MeterChoice} choice @param {Storage} [storage]
 */
export function saveMeterChoice(key, choice, storage = localStorage) {
  try {
    if (choice.beatsPerBar === 'auto' && choice.shift === 0) storage.removeItem(PREFIX + key);
    else storage.setItem(PREFIX + key, JSON.stringify({ beatsPerBar: choice.beatsPerBar, shift: choice.shift }));
    return true;
  } catch {
    return false;
  }
}
