// The core's refusals that have a common cause, said plainly: each entry matches the English detail a core
// function writes (wasm/core/…, the text after "name: ") and gives the sentence's key in errors:cause.* with its
// values rounded for people. A detail that matches none gets its code's general sentence (error-message.js).
// tests/wasm/core-refusals.test.mjs provokes each refusal in the built core, so a changed wording in C++ fails
// there rather than falling back to the general sentence unnoticed.

/** Seconds as people read them: whole seconds from 10 s up, else one decimal ("2 s", "2.4 s"). */
export const seconds = (/** @type {number} */ s) => (Math.abs(s) >= 10 ? Math.round(s) : Math.round(s * 10) / 10);
/** A tempo in whole BPM. */
export const bpm = (/** @type {number} */ b) => Math.round(b);
const number = (/** @type {string} */ text) => Number(text);

/** @type {[RegExp, string, (match: RegExpExecArray) => Record<string, number>][]} [pattern over the detail, key under errors:cause., values from the match] */
const REFUSALS = [
  // rhythm/estimate_tempo.cpp: the music (or the motion's curve) is shorter than two periods of the slowest tempo.
  [/estimate_tempo: ([\d.]+) s of curve is too short for a ([\d.]+) BPM beat \(needs two periods, ([\d.]+) s\)/,
    'tooShortForTempo', (m) => ({ seconds: seconds(number(m[1])), bpm: bpm(number(m[2])), needed: seconds(number(m[3])) })],
  [/estimate_tempo: the curve is constant/, 'noChange', () => ({})],
  [/estimate_tempo: no periodicity between ([\d.]+) and ([\d.]+) BPM/, 'noSteadyBeatBetween',
    (m) => ({ min: bpm(number(m[1])), max: bpm(number(m[2])) })],
  [/estimate_tempo: the curve has no positive periodicity/, 'noSteadyBeat', () => ({})],
  [/track_beats: no onsets/, 'silentMusic', () => ({})],
  [/beat accents: need at least two beats/, 'tooFewBeats', () => ({})],
  [/synthesize_music: needs at least two beats/, 'tooFewBeats', () => ({})],
  // lowdim/find_cycle.cpp: the Eigen view, Learn and the mini study look for a repeating cycle of keyposes.
  [/find_cycle: the keyposes do not repeat/, 'noRepeat', () => ({})],
  [/find_cycle: (\d+) keyposes cannot show a repeating cycle/, 'tooFewKeyposesForCycle', (m) => ({ count: number(m[1]) })],
  [/find_cycle: every keypose has the same posture/, 'samePosture', () => ({})],
  [/find_cycle: no period between/, 'noRepeat', () => ({})],
  [/(\d+) complete cycles found/, 'noRepeat', () => ({})],
  [/build_eigen_prototype: (\d+) poses, at least 2/, 'tooFewPoses', (m) => ({ count: number(m[1]) })],
  [/segment_tasks: (\d+) keyposes make no segment/, 'tooFewKeyposesForSegments', (m) => ({ count: number(m[1]) })],
  [/optimal_keyposes: no beat falls inside the take/, 'noBeatInTake', () => ({})],
  [/optimal_keyposes: (\d+) frames, need at least 3/, 'takeTooShort', () => ({})],
  [/interpolation_error: no keypose inside the take/, 'noKeyposeInTake', () => ({})],
  [/rigid clusters of two or more, too few for a body|no marker cluster at|no two marker clusters at the feet|too few markers to label/,
    'markersNotABody', () => ({})],
];

/**
 * The plain sentence for a core refusal's detail, as {key, values}, or null when the detail has no common cause
 * on the list.
 * @param {string} detail the core's English text
 * @returns {{key: string, values: Record<string, number>} | null}
 */
export function refusalCause(detail) {
  for (const [pattern, key, values] of REFUSALS) {
    const match = pattern.exec(String(detail ?? ''));
    if (match) return { key: `errors:cause.${key}`, values: values(match) };
  }
  return null;
}
