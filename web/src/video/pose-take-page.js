// The batch page (pose-take.html): one video file in, its joint take out, through the studio's own pose pipeline
// (the same modules as the video panel: open, sample, estimate, landmarks to the core's joint JSON). A script
// (scripts/estimate-videos.mjs) drives it in headless Chromium: it puts a file in #video-input and calls
// window.keyposePoseTake.fromInput(options).
import { t, translateElements } from '../i18n/i18n.js';
import { errorMessage } from '../ui/error-message.js';
import { estimateVideoPoses } from './estimate-video-poses.js';
import { LANDMARK_COUNT, landmarksToJoints } from './landmarks-to-joints.js';
import { openVideoElement } from './sample-video-frames.js';
import { createVideoEstimator, DEFAULT_ESTIMATOR, DEFAULT_MODEL, DEFAULT_RATE } from './video-estimator.js';

/**
 * A message ({key, values}) as English text: the script's log is English, as the core's messages are.
 * @param {import('../ui/message-text.js').Message} content
 * @returns {string}
 */
function englishText(content) {
  const values = Object.fromEntries(Object.entries(content.values ?? {}).map(([k, v]) => [k, v?.key ? englishText(v) : v]));
  return t(content.key, { ...values, lng: 'en' });
}

// The CPU landmarker is kept from one video to the next (loading it costs seconds; its timestamps keep rising, and
// a person it followed who is not in the next video's first frame is looked for afresh); the WebGL solution is made
// anew for each video, as the studio does.
/** @type {{model: string, poses: import('./video-types').PoseEstimator} | null} */
let kept = null;
/**
 * @param {string} estimator
 * @param {string} model
 */
async function estimatorFor(estimator, model) {
  if (estimator !== 'cpu') return { poses: await createVideoEstimator({ estimator, model }), own: true };
  if (kept?.model !== model) {
    kept?.poses.close();
    kept = null;
    kept = { model, poses: await createVideoEstimator({ estimator, model }) };
  }
  return { poses: kept.poses, own: false };
}

/**
 * @typedef {{frames: number, posedFrames: number, confidentFrames: number, secondsPerFrame: number,
 *   loadSeconds: number, width: number, height: number, duration: number}} Measured
 */

/**
 * @param {File} file
 * @param {{rate?: number, maxSeconds?: number, estimator?: string, model?: string}} [options]
 * @returns {Promise<({ok: true, joints: string} & Measured) | ({ok: false, error: string} & Partial<Measured>)>} joints: the keypose-joints JSON the video panel's
 *   "Save pose take" writes; posedFrames: frames with a pose, confidentFrames: with every limb landmark seen. A
 *   video in which nobody was found is not ok but keeps its measurements.
 */
export async function poseTake(file, { rate = DEFAULT_RATE, maxSeconds = Infinity, estimator = DEFAULT_ESTIMATOR, model = DEFAULT_MODEL } = {}) {
  const url = URL.createObjectURL(file);
  let video = null;
  let chosen = null;
  try {
    video = await openVideoElement(url, file.name);
    const loading = performance.now();
    chosen = await estimatorFor(estimator, model);
    const loadSeconds = (performance.now() - loading) / 1000;
    const run = await estimateVideoPoses({ video, estimator: chosen.poses, rate, maxSeconds });
    const frames = run.times.length;
    const base = file.name.replace(/\.[^.]+$/, '');
    const { json, confidentFrames } = landmarksToJoints(run.landmarks, { fps: rate, subject: base });
    const stride = LANDMARK_COUNT * 4;
    const posedFrames = Array.from({ length: frames }, (_, f) => run.landmarks[f * stride]).filter(Number.isFinite).length;
    const measured = { frames, posedFrames, confidentFrames, secondsPerFrame: run.secondsPerFrame, loadSeconds,
      width: video.videoWidth, height: video.videoHeight, duration: video.duration };
    // As in the studio: a video in which nobody was found makes no take.
    if (confidentFrames === 0) return { ok: false, error: englishText({ key: 'video:nobody', values: { file: file.name, frames } }), ...measured };
    return { ok: true, joints: JSON.stringify(json), ...measured };
  } catch (error) {
    // The cause (MediaPipe's own words, when it would not load) goes with the message: the log is for whoever runs the batch.
    const failure = /** @type {{cause?: any} | null | undefined} */ (error);  // any: whatever the library threw
    const cause = failure?.cause ? ` (${failure.cause.message ?? failure.cause})` : '';
    return { ok: false, error: englishText(errorMessage(error)) + cause };
  } finally {
    if (chosen?.own) chosen.poses.close();
    video?.removeAttribute('src');
    URL.revokeObjectURL(url);
  }
}

translateElements(document.body);
const input = /** @type {HTMLInputElement} */ (document.getElementById('video-input'));
/** @type {Window & {keyposePoseTake?: object}} */ (window).keyposePoseTake = {
  fromInput: (/** @type {Parameters<typeof poseTake>[1]} */ options) => (input.files?.[0] ? poseTake(input.files[0], options)
    : Promise.resolve({ ok: false, error: 'no video file in #video-input' })),
};
document.body.dataset.ready = 'true';
