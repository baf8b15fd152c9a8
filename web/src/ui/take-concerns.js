// Which of the core's warnings about a take are worth a ⚠ on its card: something missing or unsure (markers
// never seen or placed from the model, gaps filled, a unit guessed, frames dropped), not the notes every take
// of its kind gets (a skeleton's 33 virtual markers, a Y-up file turned upright, a size in the file's own unit).
import { MARKER_COUNT } from '../body-model.js';

const NOTES = [
  /^all \d+ body markers are virtual, synthesised from /,
  /: turned upright \(head above the feet\)$/,
  /^size from the file's unit /,
];

/** The warnings that are concerns (the notes left out). @param {string[]} warnings */
export function concerningWarnings(warnings) {
  return warnings.filter((w) => !NOTES.some((note) => note.test(w)));
}

/**
 * Whether a take's card shows ⚠: a body marker not found, or a warning that is a concern.
 * @param {{found: Uint8Array, warnings: string[]}} take
 */
export function takeNeedsAttention(take) {
  const found = take.found.reduce((/** @type {number} */ a, b) => a + b, 0);
  return found < MARKER_COUNT || concerningWarnings(take.warnings).length > 0;
}
