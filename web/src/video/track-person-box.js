// Following one chosen person through a video with several people in it: the estimator sees only a region of
// the frame around that person, and the region follows the person's landmarks from frame to frame, so a
// passer-by elsewhere in the picture is never looked at. Boxes are {x, y, width, height} in 0..1 of the frame.
// Pure: no DOM, tested in node.

const MARGIN = 1.4;           // the next box is the landmarks' bounding square grown by this factor
const MIN_SIDE = 0.25;        // of the frame's height: never shrink onto a part of the body
const FIRST_BAND_WIDTH = 0.45;  // of the frame's height: a standing person fits, the people beside mostly do not
const MAX_SIDE = 0.8;         // of the frame's height: the whole street is never looked at
const GROWTH = 1.25;          // a region grows slowly: a sudden large box is someone else's limbs, not the dancer

/** @typedef {import('./video-types').Box} Box */

const clamp01 = (/** @type {number} */ v) => Math.min(1, Math.max(0, v));

/**
 * A box from centre and size in frame units, kept inside the frame.
 * @param {number} cx
 * @param {number} cy
 * @param {number} width
 * @param {number} height
 * @returns {Box}
 */
function boxAround(cx, cy, width, height) {
  const w = Math.min(1, width);
  const h = Math.min(1, height);
  return { x: clamp01(Math.min(cx - w / 2, 1 - w)), y: clamp01(Math.min(cy - h / 2, 1 - h)), width: w, height: h };
}

/** The region first searched for the person the user clicked at `point` ({x, y} in 0..1): a full-height band
 * (the estimator's detector finds a whole person in it better than in a square that cuts the legs).
 * @param {import('./video-types').FramePoint} point
 * @param {number} aspect the frame's width / height
 */
export function firstBox(point, aspect) {
  return boxAround(point.x, 0.5, FIRST_BAND_WIDTH / aspect, 1);
}

/**
 * The region for the next frame from this frame's image landmarks (0..1 of `box`, as the estimator gives them
 * for the cropped picture); `box` itself when no landmark was seen (the person is looked for there again).
 * @param {Array<{x: number, y: number, visibility?: number}>|null} landmarks
 * @param {Box} box the region the landmarks were found in
 * @param {number} aspect the frame's width / height
 */
export function nextBox(landmarks, box, aspect, minVisibility = 0.5) {
  const seen = (landmarks ?? []).filter((p) => (p.visibility ?? 1) >= minVisibility);
  if (seen.length < 4) return box;
  // Landmarks outside the region are the estimator's guesses: they may not pull the region onto someone else.
  const xs = seen.map((p) => box.x + clamp01(p.x) * box.width);
  const ys = seen.map((p) => box.y + clamp01(p.y) * box.height);
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  // A square in pixels (side in frame-height units) that grows by at most GROWTH a frame.
  const previous = Math.max(box.width * aspect, box.height);
  const side = Math.min(MAX_SIDE, GROWTH * previous, Math.max(MIN_SIDE, MARGIN * Math.max((x1 - x0) * aspect, y1 - y0)));
  return boxAround((x0 + x1) / 2, (y0 + y1) / 2, side / aspect, side);
}

/**
 * The box as the image landmarks' frame: a landmark's position in the whole frame.
 * @param {import('./video-types').FramePoint} point
 * @param {Box} box
 */
export function toFrame(point, box) {
  return { x: box.x + point.x * box.width, y: box.y + point.y * box.height };
}
