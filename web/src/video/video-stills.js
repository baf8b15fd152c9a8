// Stills of a video at given times (the keyposes' frames), for the strip and the sheet: a second offscreen <video>
// is seeked to each time and the frame, or the tracked dancer's region of it, drawn into a small canvas.
import { openVideoElement, seek } from './sample-video-frames.js';

/**
 * @template K
 * @param {string} url the video's object URL
 * @param {Array<{key: K, time: number, box?: import('./video-types').Box}>} wanted
 * @param {{height?: number}} [size] stills are this tall, as wide as the region's shape says
 * @returns {Promise<Map<K, HTMLCanvasElement>>} key → still
 */
export async function captureStills(url, wanted, { height = 192 } = {}) {
  const video = await openVideoElement(url, 'video');
  /** @type {Map<K, HTMLCanvasElement>} */
  const stills = new Map();
  try {
    for (const { key, time, box = { x: 0, y: 0, width: 1, height: 1 } } of wanted) {
      await seek(video, Math.min(time, video.duration - 1e-3));
      const sw = box.width * video.videoWidth;
      const sh = box.height * video.videoHeight;
      const canvas = document.createElement('canvas');
      canvas.height = height;
      canvas.width = Math.max(1, Math.round((height * sw) / sh));
      /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d')).drawImage(video, box.x * video.videoWidth, box.y * video.videoHeight, sw, sh, 0, 0, canvas.width, canvas.height);
      stills.set(key, canvas);
    }
  } finally {
    video.removeAttribute('src');
    video.load();
  }
  return stills;
}
