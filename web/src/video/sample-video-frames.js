// A video file as frames at a chosen rate: an offscreen <video> is seeked to each sample time and the frame (or
// a region of it) drawn into a canvas the pose estimator reads. Times are the video's own media timestamps.
import { LocalizedError } from '../ui/error-message.js';

const MAX_SIDE = 640;  // larger frames only cost time: BlazePose looks at 256×256

/**
 * Opens the file in a <video> that is never shown; rejects with a clear message when the browser cannot.
 * @param {string} url
 * @param {string} fileName
 * @returns {Promise<HTMLVideoElement>}
 */
export function openVideoElement(url, fileName) {
  return new Promise((resolve, reject) => {
    const video = document.createElement('video');
    video.muted = true;
    video.playsInline = true;
    video.preload = 'auto';
    video.onloadeddata = async () => {
      if (!video.videoWidth) { reject(new LocalizedError('video:noPicture', { file: fileName })); return; }
      // WebM written by a browser's MediaRecorder has no duration in its header: seeking far finds the end.
      if (!Number.isFinite(video.duration)) {
        await new Promise(/** @param {(value?: void) => void} done */ (done) => { video.ondurationchange = () => Number.isFinite(video.duration) && done(); video.currentTime = 1e7; });
        video.ondurationchange = null;
        await seek(video, 0);
      }
      resolve(video);
    };
    video.onerror = () => reject(new LocalizedError('video:notPlayable', { file: fileName }));
    video.src = url;
  });
}

/**
 * @param {HTMLVideoElement} video
 * @param {number} seconds
 * @returns {Promise<void>}
 */
export function seek(video, seconds) {
  return new Promise((resolve) => {
    if (Math.abs(video.currentTime - seconds) < 1e-4 && video.readyState >= 2) { resolve(); return; }
    video.addEventListener('seeked', () => resolve(), { once: true });
    video.currentTime = seconds;
  });
}

/**
 * The sample times: frame i at i / rate, up to the duration (or `maxSeconds`).
 * @param {number} duration
 * @param {number} rate
 */
export function sampleTimes(duration, rate, maxSeconds = Infinity) {
  const end = Math.min(duration, maxSeconds);
  const count = Math.max(1, Math.floor(end * rate + 1e-6));
  return Float64Array.from({ length: count }, (_, i) => i / rate);
}

/**
 * Draws the current frame, or the region `box` of it ({x, y, width, height} in 0..1 of the frame), into `canvas`.
 * @param {HTMLVideoElement} video
 * @param {HTMLCanvasElement} canvas
 * @param {import('./video-types').Box} [box]
 * @returns the canvas
 */
export function drawFrame(video, canvas, box = { x: 0, y: 0, width: 1, height: 1 }) {
  const sw = box.width * video.videoWidth;
  const sh = box.height * video.videoHeight;
  const scale = Math.min(1, MAX_SIDE / Math.max(sw, sh));
  canvas.width = Math.max(1, Math.round(sw * scale));
  canvas.height = Math.max(1, Math.round(sh * scale));
  /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d')).drawImage(video, box.x * video.videoWidth, box.y * video.videoHeight, sw, sh, 0, 0, canvas.width, canvas.height);
  return canvas;
}
