// Exports of the low-dimensional motion view: a rebuilt cycle as TRC (written by the core) and the eigen
// prototype as JSON (the data the analysis keeps: mean pose, components, eigenvalues, ρ).
import { bodyModel, centerMarkers } from '../body-model.js';
import { downloadText, safeFileName } from '../export/download.js';

// Normalised poses have the first frame's waist centre at the origin (feet below the floor); the TRC stands
// the figure on the floor instead, with the waist at the body model's rest height.
const restWaistHeight = centerMarkers.reduce((sum, m) => sum + bodyModel.markers[m].rest[2], 0) / centerMarkers.length;

/**
 * Downloads normalised `positions` (#frames·99) as TRC, lifted by the rest waist height.
 * @param {{writeTrc: (positions: Float32Array, fps: number) => Promise<string>}} session the analysis session (the core writes it)
 * @param {Float32Array} positions
 * @param {number} fps
 * @param {string} fileStem
 */
export async function exportTrc(session, positions, fps, fileStem) {
  const copy = positions.slice();
  for (let i = 2; i < copy.length; i += 3) copy[i] += restWaistHeight;
  const text = await session.writeTrc(copy, fps);
  downloadText(text, `${safeFileName(fileStem)}.trc`, 'text/plain');
}

/**
 * The eigen prototype of a lowDim result as a plain JSON-able object.
 * @param {import('../core/boundary').LowDimModelResult | import('../core/boundary').LowDimResult} result
 * @param {string[]} takeNames
 */
export function prototypeJson(result, takeNames) {
  const p = result.prototype;
  const components = [];
  for (let c = 0; c < p.componentCount; c++) components.push(Array.from(p.components.subarray(c * p.dim, (c + 1) * p.dim)));
  return {
    kind: 'keypose-eigen-prototype',
    approach: p.approach,
    description: 'Built from the keyposes of one normalised cycle of each take (dissertation 3.3). Poses are ' +
      'x, y, z per marker in body-model order, metres, Z up; components are rows of that layout.',
    markers: bodyModel.markers.map((m) => m.name),
    mean: Array.from(p.mean),
    components,
    eigenvalues: Array.from(p.eigenvalues),
    variance: { keypose: Array.from(result.variance.keypose), uniform: Array.from(result.variance.uniform) },
    takes: result.takes.map((/** @type {import('../core/boundary').LowDimTakeSummary} */ t, /** @type {number} */ i) => ({
      name: takeNames[i], cycle: { start: t.cycle.start, end: t.cycle.end }, keyposeFrames: Array.from(t.keyposeFrames),
    })),
  };
}

/** @param {Parameters<typeof prototypeJson>[0]} result @param {string[]} takeNames */
export function exportPrototypeJson(result, takeNames) {
  downloadText(JSON.stringify(prototypeJson(result, takeNames), null, 1), `eigen-prototype-approach${result.prototype.approach}.json`,
    'application/json');
}
