// The lowDim worker request built from the app state: every take that has keyposes, its positions copied so
// that the copy can move to the worker.
export const REBUILT_DIMS = [1, 2, 3, 4, 5, 6];

/**
 * A user-marked cycle when both of its ends are marked in the right order, else null (the core's rule decides:
 * the cycle find_cycle finds, else the take's excerpt).
 * @param {import('../app-state.js').MarkedCycle | null | undefined} cycle
 * @returns {{start: number, end: number} | null}
 */
export function markedCycle(cycle) {
  const { start, end } = cycle ?? {};
  if (typeof start !== 'number' || typeof end !== 'number' || !Number.isInteger(start) || !Number.isInteger(end)) return null;
  return end > start + 1 ? { start, end } : null;
}

/**
 * Ascending, distinct keypose frames of one take's analysis.
 * @param {{keyposes: {frame: number}[]}} analysis
 */
export function keyposeFrames(analysis) {
  const frames = [...new Set(analysis.keyposes.map((k) => k.frame))].sort((a, b) => a - b);
  return Int32Array.from(frames);
}

/**
 * @param {import('../app-state.js').AppState} state
 * @param {number} approach 1 or 2
 * @returns {{args: import('../core/boundary').LowDimArgs, transfer: ArrayBuffer[], takeIds: number[]}} takeIds[i]
 * is the state id of args.takes[i]
 */
export function buildLowDimRequest(state, approach) {
  const takes = [];
  const transfer = [];
  const takeIds = [];
  for (const take of state.takes) {
    const analysis = state.keyposes.get(take.id);
    if (!analysis) continue;
    const positions = take.positions.slice();
    const frames = keyposeFrames(analysis);
    const cycle = markedCycle(state.cycles?.get(take.id));
    takes.push({ name: take.name, positions, fps: take.fps, keyposeFrames: frames, ...(cycle ? { cycle } : {}) });
    transfer.push(positions.buffer, frames.buffer);
    takeIds.push(take.id);
  }
  const dims = Int32Array.from(REBUILT_DIMS);
  transfer.push(dims.buffer);
  return { args: { takes, dims, approach }, transfer, takeIds };
}
