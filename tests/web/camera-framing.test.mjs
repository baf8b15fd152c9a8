// The stage camera's framing: the following camera's smoothing is the same glide at any frame rate, and the fit
// distance puts every corner of a box inside the view, tightly (a little closer and a corner leaves it).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import * as THREE from 'three';
import { fitDistance, smoothingShare } from '../../web/src/view/camera-framing.js';

test('smoothing closes nothing in no time, 1 − 1/e in one time constant, and the same over one or two frames', () => {
  assert.equal(smoothingShare(0, 0.25), 0);
  assert.ok(Math.abs(smoothingShare(0.25, 0.25) - (1 - Math.exp(-1))) < 1e-12);
  const oneFrame = smoothingShare(0.04, 0.25);
  const twoHalfFrames = 1 - (1 - smoothingShare(0.02, 0.25)) ** 2;
  assert.ok(Math.abs(oneFrame - twoHalfFrames) < 1e-12, `${oneFrame} vs ${twoHalfFrames}`);
  assert.ok(smoothingShare(10, 0.25) > 0.999999);
});

/** The box's corners in normalised device coordinates, seen from `distance` along `direction`. */
function cornersSeen(box, direction, distance, camera) {
  const center = box.getCenter(new THREE.Vector3());
  camera.position.copy(center).addScaledVector(direction, distance);
  camera.lookAt(center);
  camera.updateMatrixWorld();
  camera.updateProjectionMatrix();
  const corners = [];
  for (let c = 0; c < 8; c++) {
    corners.push(new THREE.Vector3(c & 1 ? box.max.x : box.min.x, c & 2 ? box.max.y : box.min.y, c & 4 ? box.max.z : box.min.z).project(camera));
  }
  return corners;
}

test('at the fit distance every corner of a wide box of performers is in view; 5 % closer one is not', () => {
  const camera = new THREE.PerspectiveCamera(40, 1.6, 0.05, 200);
  camera.up.set(0, 0, 1);
  const box = new THREE.Box3(new THREE.Vector3(-6.4, -1.5, 0), new THREE.Vector3(6.4, 2.5, 1.9));  // 8 lanes of dancers
  for (const direction of [new THREE.Vector3(0, -1, 0.22).normalize(), new THREE.Vector3(1, -1, 0.6).normalize()]) {
    const inside = (p) => Math.abs(p.x) <= 1 + 1e-9 && Math.abs(p.y) <= 1 + 1e-9;
    const distance = fitDistance(box, direction, camera, 1);
    assert.ok(cornersSeen(box, direction, distance, camera).every(inside), 'all corners in view at the fit distance');
    assert.ok(!cornersSeen(box, direction, 0.95 * distance, camera).every(inside), 'a corner leaves the view closer in');
  }
});
