// The video module's pure parts: MediaPipe world landmarks → the core's joint JSON, and the person-following box.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { JOINT_NAMES, LANDMARK_COUNT, MEDIAPIPE_NAMES, landmarksToJoints } from '../../web/src/video/landmarks-to-joints.js';
import { firstBox, nextBox } from '../../web/src/video/track-person-box.js';

const at = (name) => MEDIAPIPE_NAMES.indexOf(name);

/** One frame of landmarks: every landmark at (x, y, z) with the given visibility, some overridden. */
function frame({ visibility = 0.9, overrides = {} } = {}) {
  const out = new Float32Array(LANDMARK_COUNT * 4);
  for (let j = 0; j < LANDMARK_COUNT; j++) out.set([0.1, -0.2, 0.05, visibility], j * 4);
  for (const [name, values] of Object.entries(overrides)) out.set(values, at(name) * 4);
  return out;
}
const frames = (...list) => { const out = new Float32Array(list.length * LANDMARK_COUNT * 4); list.forEach((f, i) => out.set(f, i * LANDMARK_COUNT * 4)); return out; };

test('the landmarks get names the core joint mapper recognises for hips, knees, ankles, toes, hands and head', () => {
  for (const name of ['left_hip', 'right_knee', 'left_ankle', 'right_shoulder', 'left_elbow', 'right_wrist', 'left_toe', 'right_heel', 'left_hand', 'right_thumb', 'head_left', 'head_right']) {
    assert.ok(JOINT_NAMES.includes(name), name);
  }
  assert.equal(JOINT_NAMES[at('left_ear')], 'head_left');
  assert.equal(JOINT_NAMES[at('right_foot_index')], 'right_toe');
  assert.equal(new Set(JOINT_NAMES).size, LANDMARK_COUNT);
});

test('MediaPipe Y-down, camera-forward coordinates become Y up and towards the camera, feet on the floor', () => {
  const ankleY = 0.9;  // 0.9 m below the hips (Y down)
  const feet = Object.fromEntries(['left_ankle', 'right_ankle', 'left_heel', 'right_heel', 'left_foot_index', 'right_foot_index'].map((n) => [n, [0, ankleY, 0.2, 0.9]]));
  const { json } = landmarksToJoints(frames(frame({ overrides: { ...feet, nose: [0.01, -0.6, -0.3, 0.99] } })), { fps: 15 });
  assert.equal(json.format, 'keypose-joints');
  assert.equal(json.up, 'y');
  assert.equal(json.unit, 'm');
  const nose = json.frames[0].slice(at('nose') * 3, at('nose') * 3 + 3);
  assert.deepEqual(nose, [0.01, 1.5, 0.3]);  // 0.6 m above the hips, which stand 0.9 m above the feet
  assert.equal(json.frames[0][at('left_ankle') * 3 + 1], 0);
});

test('a low-visibility landmark is null (missing, for the core to fill) and counts against the frame confidence', () => {
  const { json, confidence, confidentFrames } = landmarksToJoints(frames(frame(), frame({ overrides: { left_knee: [0, 0.4, 0, 0.2] } })), { fps: 15 });
  assert.deepEqual(json.frames[1].slice(at('left_knee') * 3, at('left_knee') * 3 + 3), [null, null, null]);
  assert.equal(confidence[0], 1);
  assert.ok(Math.abs(confidence[1] - 32 / 33) < 1e-6);
  assert.equal(confidentFrames, 1);  // the knee is essential
});

test('a frame without a pose (NaN) is all null with confidence 0', () => {
  const empty = new Float32Array(LANDMARK_COUNT * 4).fill(NaN);
  const { json, confidence, confidentFrames } = landmarksToJoints(frames(empty, frame()), { fps: 5, subject: 'clip' });
  assert.ok(json.frames[0].every((v) => v === null));
  assert.equal(confidence[0], 0);
  assert.equal(confidentFrames, 1);
  assert.equal(json.subject, 'clip');
  assert.equal(json.fps, 5);
});

test('the person box starts as a narrow full-height band around the click and follows the landmarks', () => {
  const aspect = 16 / 9;
  const box = firstBox({ x: 0.7, y: 0.4 }, aspect);
  assert.equal(box.height, 1);
  assert.ok(box.width < 0.3);
  assert.ok(Math.abs(box.x + box.width / 2 - 0.7) < 1e-9);
  // A person in the box's middle, half the frame tall.
  const person = [{ x: 0.5, y: 0.25, visibility: 1 }, { x: 0.4, y: 0.75, visibility: 1 }, { x: 0.6, y: 0.75, visibility: 1 }, { x: 0.5, y: 0.5, visibility: 1 }];
  const next = nextBox(person, box, aspect);
  assert.ok(next.height <= 0.8 && next.height > 0.5, `height ${next.height}`);
  assert.ok(Math.abs(next.x + next.width / 2 - 0.7) < 1e-6);
  assert.deepEqual(nextBox(null, box, aspect), box);
  assert.deepEqual(nextBox(person.map((p) => ({ ...p, visibility: 0.1 })), box, aspect), box);
});

test('the person box stays inside the frame at its edge', () => {
  const box = firstBox({ x: 0.98, y: 0.5 }, 16 / 9);
  assert.ok(box.x >= 0 && box.x + box.width <= 1 + 1e-9);
});

test('the person box grows slowly and ignores guessed landmarks outside it, so it cannot jump to a passer-by', () => {
  const aspect = 16 / 9;
  const box = { x: 0.4, y: 0.2, width: 0.2, height: 0.36 };  // side 0.36 of the frame's height
  const spread = [{ x: -3, y: 0, visibility: 1 }, { x: 4, y: 1, visibility: 1 }, { x: 0.5, y: 0.5, visibility: 1 }, { x: 0.5, y: 0.9, visibility: 1 }];
  const next = nextBox(spread, box, aspect);
  assert.ok(next.height <= 1.25 * 0.36 + 1e-9, `height ${next.height}`);
  assert.ok(next.x >= 0.4 - 0.2 && next.x + next.width <= 0.6 + 0.2, `x ${next.x}..${next.x + next.width}`);
});
