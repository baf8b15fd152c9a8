// A frame rate as people say it: "120 fps" (a C3D's 119.99998 too), "29.97 fps", "25 fps assumed" when the file
// gives no rate and the reader's default stands in.
import { t } from '../i18n/i18n.js';

/** @param {number} fps @param {boolean} [assumed] */
export function fpsText(fps, assumed = false) {
  return t(assumed ? 'rigs:fpsAssumed' : 'rigs:fps', { fps: Number(fps.toFixed(2)) });
}
