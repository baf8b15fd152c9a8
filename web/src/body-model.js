// The body model, read from the same shared/body-model.json the C++ core embeds.
import model from '@shared/body-model.json';

export const bodyModel = model;
export const MARKER_COUNT = model.markers.length;
export const markerIndex = new Map(model.markers.map((m, i) => [m.name, i]));

/**
 * A marker's index by name; the body model names only its own markers as parents and centre markers, so a miss is
 * a broken shared/body-model.json and says so.
 * @param {string} name
 */
function indexOf(name) {
  const index = markerIndex.get(name);
  if (index === undefined) throw new Error(`shared/body-model.json names an unknown marker '${name}'`);
  return index;
}

/**
 * Bones as [parentIndex, childIndex]; -1 is the waist centre (the mean of the waist markers).
 * @type {[number, number][]}
 */
export const bones = model.markers.map((m, i) => [m.parent === model.center.name ? -1 : indexOf(m.parent), i]);
/** @type {number[]} */
export const centerMarkers = model.center.from_markers.map(indexOf);
