// The recognizeStyle worker request built from the app state: every take with keyposes, labelled with its
// name as the person, its positions copied so that the copy can move to the worker.

// find_cycle needs the cycle seen twice: with fewer keyposes a take cannot be cut into tasks.
export const MIN_KEYPOSES = 4;

// Keyposes this far outside the demo's danced span still count (0.1 s at 60 fps, as the core's test).
const DANCE_MARGIN_FRAMES = 6;

export const KeyposeSource = Object.freeze({
  EXTRACTED: 'extracted',  // the keyposes the app extracted (for the demo: trimmed to the danced span)
  TRUTH: 'truth',          // the demo's ground-truth keyposes
});

/**
 * @typedef {import('../app-state.js').AppState} AppState
 * @typedef {import('../app-state.js').Take} Take
 * @typedef {(typeof KeyposeSource)[keyof typeof KeyposeSource]} KeyposeSourceName
 * @typedef {{source: KeyposeSourceName, trainCycle: number, alien: boolean, epsilon: {task?: number, person?: number},
 *   leaveOut: {person?: string, task?: string}, probeOnlyTakeId?: number | null}} StyleAsk
 */

/**
 * The demo truth's record of a take (its performer index), or null.
 * @param {AppState} state
 * @param {Take} take
 */
export function demoTruthOf(state, take) {
  if (take.source !== 'demo' || take.demoPerformer === undefined) return null;
  return state.demoTruth?.performers?.[take.demoPerformer] ?? null;  // by index: the name follows the language
}

/**
 * Ascending, distinct keypose frames for one take. The demo's ready pose before and after the dance is still,
 * and its keyposes belong to no cycle: they are dropped with the demo's truth span.
 * @param {AppState} state
 * @param {Take} take
 * @param {{keyposes: {frame: number}[]}} analysis
 * @param {KeyposeSourceName} source
 */
export function styleKeyposeFrames(state, take, analysis, source) {
  const truth = demoTruthOf(state, take);
  if (source === KeyposeSource.TRUTH && truth) return Int32Array.from(truth.keyposes.frames);
  let frames = [...new Set(analysis.keyposes.map((k) => k.frame))].sort((a, b) => a - b);
  if (truth) {
    const dance = truth.keyposes.frames;
    frames = frames.filter((f) => f >= dance[0] - DANCE_MARGIN_FRAMES && f <= dance[dance.length - 1] + DANCE_MARGIN_FRAMES);
  }
  return Int32Array.from(frames);
}

/**
 * @param {AppState} state
 * @param {StyleAsk} asked epsilon: what the user set (absent: the core's); probeOnlyTakeId: a take sent without its
 *   person label: recognised, never trained on (e.g. a dropped new take)
 * @returns {{args: import('../core/boundary').RecognizeStyleArgs, transfer: ArrayBuffer[], takeIds: number[], skipped: string[]}}
 *   takeIds[i] is the state id of args.takes[i]; skipped names the takes with too few keyposes to find their cycle
 */
export function buildStyleRequest(state, { source, trainCycle, alien, epsilon, leaveOut, probeOnlyTakeId = null }) {
  const takes = [];
  const transfer = [];
  const takeIds = [];
  const skipped = [];
  for (const take of state.takes) {
    const analysis = state.keyposes.get(take.id);
    if (!analysis) continue;
    const keyposeFrames = styleKeyposeFrames(state, take, analysis, source);
    if (keyposeFrames.length < MIN_KEYPOSES) {
      skipped.push(take.name);
      continue;
    }
    const positions = take.positions.slice();
    takes.push({ positions, fps: take.fps, keyposeFrames, person: take.id === probeOnlyTakeId ? '' : take.name });
    transfer.push(positions.buffer, keyposeFrames.buffer);
    takeIds.push(take.id);
  }
  return { args: { takes, trainCycle, alien, epsilon, leaveOut }, transfer, takeIds, skipped };
}
