// MediaPipe Pose's 33 world landmarks → the core's generic joint JSON ("keypose-joints", read_skeleton_json.h
// layout 2), so a video's poses go through the same reader, mapper, gap filling and smoothing as every other rig.
// Pure: no DOM, tested in node.

/** MediaPipe's landmark order (BlazePose topology). */
export const LANDMARK_COUNT = 33;
export const MEDIAPIPE_NAMES = Object.freeze([
  'nose', 'left_eye_inner', 'left_eye', 'left_eye_outer', 'right_eye_inner', 'right_eye', 'right_eye_outer',
  'left_ear', 'right_ear', 'mouth_left', 'mouth_right', 'left_shoulder', 'right_shoulder', 'left_elbow',
  'right_elbow', 'left_wrist', 'right_wrist', 'left_pinky', 'right_pinky', 'left_index', 'right_index',
  'left_thumb', 'right_thumb', 'left_hip', 'right_hip', 'left_knee', 'right_knee', 'left_ankle', 'right_ankle',
  'left_heel', 'right_heel', 'left_foot_index', 'right_foot_index',
]);

// The names the core's joint mapper knows (map_joints_to_body.h, the 23-joint dance skeleton's spelling): the
// ears are the head's two sides, the index finger's knuckle the hand, the foot index the toe. The rest keep
// MediaPipe's names (the mapper does not use them).
/** @type {Record<string, string>} */
const AS_MAPPER_NAMES = { left_ear: 'head_left', right_ear: 'head_right', left_index: 'left_hand',
  right_index: 'right_hand', left_foot_index: 'left_toe', right_foot_index: 'right_toe' };
export const JOINT_NAMES = Object.freeze(MEDIAPIPE_NAMES.map((n) => AS_MAPPER_NAMES[n] ?? n));

/** Below this visibility a landmark is guessed, not seen: it is marked missing and the core fills it. */
export const MIN_VISIBILITY = 0.5;

const FOOT = ['left_ankle', 'right_ankle', 'left_heel', 'right_heel', 'left_foot_index', 'right_foot_index']
  .map((n) => MEDIAPIPE_NAMES.indexOf(n));
// The landmarks without which the mapper has no body (hips, knees, ankles, shoulders, elbows, wrists).
const ESSENTIAL = [11, 12, 13, 14, 15, 16, 23, 24, 25, 26, 27, 28];

/**
 * @param {Float32Array} landmarks #frames·33·4 (x, y, z, visibility) as MediaPipe gives its world landmarks
 *   (metres, origin between the hips, x to the image's right, y down, z away from the camera); NaN for a frame
 *   without a pose
 * @param {{fps: number, subject?: string, minVisibility?: number}} options
 * @returns {{json: object, confidence: Float32Array, confidentFrames: number}} json: the keypose-joints
 *   document (Y up, metres, null for missing); confidence: per frame the share of the 33 landmarks seen;
 *   confidentFrames: frames in which every essential landmark was seen
 */
export function landmarksToJoints(landmarks, { fps, subject = 'video', minVisibility = MIN_VISIBILITY }) {
  const frames = Math.floor(landmarks.length / (LANDMARK_COUNT * 4));
  const seen = (/** @type {number} */ f, /** @type {number} */ j) => landmarks[(f * LANDMARK_COUNT + j) * 4 + 3] >= minVisibility;
  // MediaPipe's frame turned to Y up, right-handed: (x, −y, −z). Its origin is the hips in every frame, so the
  // floor is put where the feet usually are (the median over frames of the lowest seen foot point).
  const lowestFoot = [];
  for (let f = 0; f < frames; f++) {
    const ys = FOOT.filter((j) => seen(f, j)).map((j) => -landmarks[(f * LANDMARK_COUNT + j) * 4 + 1]);
    if (ys.length) lowestFoot.push(Math.min(...ys));
  }
  lowestFoot.sort((a, b) => a - b);
  const floor = lowestFoot.length ? lowestFoot[Math.floor(lowestFoot.length / 2)] : 0;

  const confidence = new Float32Array(frames);
  let confidentFrames = 0;
  const rows = [];
  for (let f = 0; f < frames; f++) {
    const row = [];
    let count = 0;
    for (let j = 0; j < LANDMARK_COUNT; j++) {
      const at = (f * LANDMARK_COUNT + j) * 4;
      if (seen(f, j)) {
        row.push(round(landmarks[at]), round(-landmarks[at + 1] - floor), round(-landmarks[at + 2]));
        count++;
      } else {
        row.push(null, null, null);
      }
    }
    confidence[f] = count / LANDMARK_COUNT;
    if (ESSENTIAL.every((j) => seen(f, j))) confidentFrames++;
    rows.push(row);
  }
  const json = { format: 'keypose-joints', fps, unit: 'm', up: 'y', subject, names: JOINT_NAMES, frames: rows };
  return { json, confidence, confidentFrames };
}

const round = (/** @type {number} */ v) => Math.round(v * 1e4) / 1e4;  // 0.1 mm: keeps the JSON small
