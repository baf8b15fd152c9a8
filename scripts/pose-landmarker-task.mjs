// The `.task` bundles MediaPipe's PoseLandmarker (@mediapipe/tasks-vision) reads, made at build time from the
// BlazePose models @mediapipe/pose ships: a task bundle is a zip holding the person detector and the landmark
// model under the names the task's graph asks for. Nothing is downloaded: the same model files the legacy
// solution ran, repackaged (vite.config.js emits them into dist/mediapipe/tasks/).
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { zipSync } from 'fflate';
import { withInputNormalization } from './tflite-metadata.mjs';

/** Landmark models @mediapipe/pose ships (pose_landmark_<model>.tflite), fastest first. */
export const POSE_MODELS = Object.freeze(['lite', 'full', 'heavy']);

// @mediapipe/pose packs its detector as the one file of pose_solution_packed_assets.data (its loader's table:
// /third_party/mediapipe/modules/pose_detection/pose_detection.tflite from byte 0 to the end).
const DETECTOR = 'pose_solution_packed_assets.data';
const FIXED_TIME = new Date('2020-01-01T00:00:00Z');  // the same bytes on every build
// The input ranges the legacy graphs give each model (pose_detection_cpu: [-1, 1]; pose_landmark_by_roi: [0, 1]),
// written as the metadata the Tasks graphs read: (pixel − mean) / std.
const DETECTOR_INPUT = { name: 'pose_detector', mean: [127.5], std: [127.5] };
const LANDMARKS_INPUT = { name: 'pose_landmarks_detector', mean: [0], std: [255] };

/**
 * @param {string} poseDir the @mediapipe/pose package folder
 * @param {'lite'|'full'|'heavy'} model
 * @returns {Uint8Array} the zip: pose_detector.tflite and pose_landmarks_detector.tflite (each with its input's
 *   normalisation as TFLite metadata), stored (tflite does not compress, and stored entries are read as they are)
 */
export function poseLandmarkerTask(poseDir, model) {
  if (!POSE_MODELS.includes(model)) throw new Error(`pose landmark model '${model}': expected one of ${POSE_MODELS.join(', ')}`);
  const entry = (file, input) => [withInputNormalization(new Uint8Array(readFileSync(path.join(poseDir, file))), input),
    { level: 0, mtime: FIXED_TIME }];
  return zipSync({
    'pose_detector.tflite': entry(DETECTOR, DETECTOR_INPUT),
    'pose_landmarks_detector.tflite': entry(`pose_landmark_${model}.tflite`, LANDMARKS_INPUT),
  });
}
