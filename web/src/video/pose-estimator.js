// MediaPipe Pose (BlazePose GHUM, @mediapipe/pose) served from the app's own origin: its script, wasm, graph and
// model are copied into dist/mediapipe/pose/ by vite.config.js and found through locateFile, so nothing is
// fetched from elsewhere. Its solution API needs the page's DOM (script tags, a WebGL canvas), so it runs on the
// page, not in a worker; the caller hands it one frame at a time and yields between frames.
import { LocalizedError } from '../ui/error-message.js';
const ASSETS = './mediapipe/pose/';

/** @typedef {typeof import('@mediapipe/pose').Pose} PoseClass */

/** @type {Promise<PoseClass> | null} */
let scriptLoaded = null;

/** @returns {Promise<PoseClass>} */
function loadScript() {
  scriptLoaded ??= new Promise((resolve, reject) => {
    const script = document.createElement('script');
    script.src = new URL(`${ASSETS}pose.js`, document.baseURI).href;
    // The script defines the class as a global; its type is the package's own declaration.
    const page = /** @type {{Pose?: PoseClass}} */ (/** @type {unknown} */ (window));
    script.onload = () => (page.Pose ? resolve(page.Pose) : reject(new LocalizedError('video:estimatorNotLoaded')));
    script.onerror = () => { scriptLoaded = null; reject(new LocalizedError('video:estimatorUnreachable')); };
    document.head.append(script);
  });
  return scriptLoaded;
}

/** WebGL is what MediaPipe runs its model on (software WebGL when there is no GPU); null when there is none. */
export function webglRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2') ?? document.createElement('canvas').getContext('webgl');
  if (!gl) return null;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
}

/**
 * A pose estimator for one run over a video.
 * @param {{modelComplexity?: 0|1}} options 0 = lite (fastest), 1 = full
 * @returns {Promise<import('./video-types').PoseEstimator>}
 *   world: 33 landmarks {x, y, z, visibility} in metres, hip-centred, Y down; image: the same in 0..1 image units.
 */
export async function createPoseEstimator({ modelComplexity = 1 } = {}) {
  if (!webglRenderer()) throw new LocalizedError('video:noWebgl');
  const Pose = await loadScript();
  const pose = new Pose({ locateFile: (/** @type {string} */ file) => new URL(`${ASSETS}${file}`, document.baseURI).href });
  // No smoothing here: frames are sampled sparsely; the core's filters smooth and fill gaps.
  pose.setOptions({ modelComplexity, smoothLandmarks: false, enableSegmentation: false, selfieMode: false,
    minDetectionConfidence: 0.5, minTrackingConfidence: 0.5 });
  /** @type {import('@mediapipe/pose').Results | null} */
  let latest = null;
  pose.onResults((results) => { latest = results; });
  await pose.initialize();
  return {
    async estimate(image) {
      latest = null;
      await pose.send({ image });
      // onResults set it during send (tsc keeps the null assigned above).
      const seen = /** @type {import('@mediapipe/pose').Results | null} */ (latest);
      return { world: seen?.poseWorldLandmarks ?? null, image: seen?.poseLandmarks ?? null };
    },
    close() { pose.close(); },
  };
}
