// How far each rebuilt limb departs from the body model's limb length (dissertation figures 3.8-3.9: a
// low-dimensional posture looks unnatural where its links stretch or shrink).
import { bodyModel, bones, centerMarkers } from '../body-model.js';

const restCenter = [0, 1, 2].map((axis) =>
  centerMarkers.reduce((sum, m) => sum + bodyModel.markers[m].rest[axis], 0) / centerMarkers.length);

/** The body model's length of every bone (body-model bone order), metres: the distance in the rest pose. */
export const restBoneLengths = bones.map(([parent, child]) => {
  const a = parent < 0 ? restCenter : bodyModel.markers[parent].rest;
  const b = bodyModel.markers[child].rest;
  return Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
});

/**
 * (length − model length) / model length of every bone at `frame` of `positions` (#frames·99); 0 for a bone
 * of zero model length.
 * @param {Float32Array} positions
 * @param {number} frame
 * @param {Float64Array} [out]
 */
export function boneLengthDeviations(positions, frame, out = new Float64Array(bones.length)) {
  const base = frame * bodyModel.markers.length * 3;
  const p = (/** @type {number} */ m, /** @type {number} */ axis) => positions[base + 3 * m + axis];
  const center = [0, 1, 2].map((axis) => centerMarkers.reduce((sum, m) => sum + p(m, axis), 0) / centerMarkers.length);
  bones.forEach(([parent, child], i) => {
    const a = parent < 0 ? center : [p(parent, 0), p(parent, 1), p(parent, 2)];
    const length = Math.hypot(p(child, 0) - a[0], p(child, 1) - a[1], p(child, 2) - a[2]);
    out[i] = restBoneLengths[i] > 0 ? (length - restBoneLengths[i]) / restBoneLengths[i] : 0;
  });
  return out;
}
