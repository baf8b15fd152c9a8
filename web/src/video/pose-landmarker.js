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
 * A pose estimator for one run over a video, one frame at a time (IMAGE mode: each frame is looked at on its own,
 * with no smoothing between frames: frames are sampled sparsely, and the core's filters smooth and fill gaps).
 * @param {{model?: 'lite'|'full'|'heavy'}} options
 * @returns {Promise<{estimate(image): Promise<{world: Array|null, image: Array|null}>, close(): void}>}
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
      runningMode: 'IMAGE', numPoses: 1, outputSegmentationMasks: false,
      minPoseDetectionConfidence: 0.5, minPosePresenceConfidence: 0.5, minTrackingConfidence: 0.5,
    });
  } catch (error) {
    throw new LocalizedError('video:estimatorNotLoaded', {}, { cause: error });
  }
  return {
    async estimate(image) {
      const result = landmarker.detect(image);
      return { world: result.worldLandmarks[0] ?? null, image: result.landmarks[0] ?? null };
    },
    close() { landmarker.close(); },
  };
}
