// MediaPipe's PoseLandmarker (@mediapipe/tasks-vision) on the CPU: the same BlazePose detector and landmark models
// as @mediapipe/pose (repackaged as .task bundles at build time, scripts/pose-landmarker-task.mjs), run by XNNPACK
// in wasm SIMD instead of WebGL. Without a GPU it is many times faster than the WebGL path, which Chromium then
// renders in software (tests/bench/bench-video-poses-browser.mjs). Its wasm and bundles are served from the app's
// own origin (dist/mediapipe/tasks/), so nothing is fetched from elsewhere.
import { LocalizedError } from '../ui/error-message.js';

const ASSETS = './mediapipe/tasks';

/** The landmark models built into the app, fastest first; 'full' is the app's. */
export const LANDMARKER_MODELS = Object.freeze(['lite', 'full', 'heavy']);

/**
 * A pose estimator for one run over a video, one frame at a time, in VIDEO mode as the legacy solution runs: the
 * person found in one frame is followed into the next (its landmarks give the next region to look at), which finds
 * a partly hidden dancer far better than looking at each frame afresh. `timeMs`: the frame's time in the video.
 * @param {{model?: 'lite'|'full'|'heavy'}} options
 * @returns {Promise<import('./video-types').PoseEstimator>}
 *   world: 33 landmarks {x, y, z, visibility} in metres, hip-centred, Y down; image: the same in 0..1 image units.
 */
export async function createPoseLandmarker({ model = 'full' } = {}) {
  if (!LANDMARKER_MODELS.includes(model)) throw new Error(`pose landmark model '${model}': expected one of ${LANDMARKER_MODELS.join(', ')}`);
  let vision;
  try {
    vision = await import('@mediapipe/tasks-vision');
  } catch (error) {
    throw new LocalizedError('video:estimatorUnreachable', {}, { cause: error });
  }
  const base = new URL(ASSETS, document.baseURI).href;
  let landmarker;
  try {
    const fileset = await vision.FilesetResolver.forVisionTasks(base);
    landmarker = await vision.PoseLandmarker.createFromOptions(fileset, {
      baseOptions: { modelAssetPath: `${base}/pose_landmarker_${model}.task`, delegate: 'CPU' },
      runningMode: 'VIDEO', numPoses: 1, outputSegmentationMasks: false,
      minPoseDetectionConfidence: 0.5, minPosePresenceConfidence: 0.5, minTrackingConfidence: 0.5,
    });
  } catch (error) {
    throw new LocalizedError('video:estimatorNotLoaded', {}, { cause: error });
  }
  let last = -Infinity;
  return {
    async estimate(image, timeMs) {
      last = Math.max(last + 1, timeMs);  // VIDEO mode wants rising timestamps (a run may start again at 0)
      const result = landmarker.detectForVideo(image, last);
      return { world: result.worldLandmarks[0] ?? null, image: result.landmarks[0] ?? null };
    },
    close() { landmarker.close(); },
  };
}
