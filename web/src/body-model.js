// The body model, read from the same shared/body-model.json the C++ core embeds.
import model from '@shared/body-model.json';

export const bodyModel = model;
export const MARKER_COUNT = model.markers.length;
export const markerIndex = new Map(model.markers.map((m, i) => [m.name, i]));

/** Bones as [parentIndex, childIndex]; -1 is the waist centre (the mean of the waist markers). */
export const bones = model.markers.map((m, i) => [m.parent === model.center.name ? -1 : markerIndex.get(m.parent), i]);
export const centerMarkers = model.center.from_markers.map((n) => markerIndex.get(n));
