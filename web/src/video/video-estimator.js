// Which pose estimator a video run uses, and with which landmark model: the CPU path (PoseLandmarker, XNNPACK in
// wasm SIMD; pose-landmarker.js) by default, the legacy WebGL solution (pose-estimator.js) on request. Both give the
// same 33 BlazePose world landmarks, so what follows (landmarks-to-joints.js, the core's mapping) is one path.
// The app's video panel and the batch page (pose-take-page.js) both start their runs here.
import { createPoseLandmarker, LANDMARKER_MODELS } from './pose-landmarker.js';
import { createPoseEstimator } from './pose-estimator.js';

export const DEFAULT_RATE = 15;
export const ESTIMATORS = Object.freeze(['cpu', 'webgl']);
export const DEFAULT_ESTIMATOR = 'cpu';
export const DEFAULT_MODEL = 'full';
/** The legacy solution's models (its modelComplexity): heavy is not copied into the app. */
const WEBGL_MODELS = Object.freeze({ lite: 0, full: 1 });

/**
 * @param {{estimator?: string, model?: string}} choice
 * @returns {Promise<import('./video-types').PoseEstimator>}
 */
export function createVideoEstimator({ estimator = DEFAULT_ESTIMATOR, model = DEFAULT_MODEL } = {}) {
  if (estimator === 'webgl') {
    if (!(model in WEBGL_MODELS)) throw new Error(`pose model '${model}' for the WebGL estimator: expected one of ${Object.keys(WEBGL_MODELS).join(', ')}`);
    return createPoseEstimator({ modelComplexity: WEBGL_MODELS[/** @type {keyof typeof WEBGL_MODELS} */ (model)] });
  }
  if (estimator !== 'cpu') throw new Error(`pose estimator '${estimator}': expected one of ${ESTIMATORS.join(', ')}`);
  // createPoseLandmarker refuses a model it does not have, with a message naming it.
  return createPoseLandmarker({ model: /** @type {'lite'|'full'|'heavy'} */ (model) });
}

/**
 * The estimator for a run: the one asked for, except that a run following a picked dancer stays on the WebGL path
 * when the CPU one was only the default: in the street clip's picked band (a tall narrow region, the partner in
 * front) the PoseLandmarker finds nobody with every limb seen where the legacy solution finds her (issue 23).
 * @param {{estimator: string, explicit: boolean, picked: boolean}} run
 */
export function estimatorFor({ estimator, explicit, picked }) {
  return picked && !explicit && estimator === 'cpu' ? 'webgl' : estimator;
}

/** The models an estimator offers. */
export const modelsOf = (/** @type {string} */ estimator) => (estimator === 'webgl' ? Object.keys(WEBGL_MODELS) : [...LANDMARKER_MODELS]);
