// Camera framing for the 3D view: the share of the way a following camera closes per frame (exponential
// smoothing, the same glide whatever the frame rate), and the camera distance at which a box fits the view.
import * as THREE from 'three';

/** The share of the remaining gap closed after `dtS` seconds with time constant `tauS` (0 for dt 0, → 1 for long dt). */
/** @param {number} dtS @param {number} tauS */
export function smoothingShare(dtS, tauS) {
  return 1 - Math.exp(-Math.max(0, dtS) / tauS);
}

/** The box (world units) holding every marker of every frame of `figures` ({take, shift}), skipping NaNs. */
/**
 * @param {{take: {positions: Float32Array}, shift: {x: number, y: number, z: number}}[]} figures
 * @returns {any} a three.js Box3 (three.js is untyped here, core/vite-imports.d.ts)
 */
export function boundsOverTakes(figures) {
  const box = new THREE.Box3();
  const point = new THREE.Vector3();
  for (const { take, shift } of figures) {
    const p = take.positions;
    for (let i = 0; i + 2 < p.length; i += 3) {
      if (Number.isFinite(p[i]) && Number.isFinite(p[i + 1]) && Number.isFinite(p[i + 2])) {
        box.expandByPoint(point.set(p[i], p[i + 1], p[i + 2]).add(shift));
      }
    }
  }
  return box;
}

/**
 * The distance from the box's centre, along `direction` (unit, from the centre towards the camera), at which a
 * perspective camera with `camera.fov` (vertical, degrees), `camera.aspect` and `camera.up` sees every corner of
 * the box: for each corner v (from the centre), depth D − v·d must reach |v·right| / tan(half width angle) and
 * |v·up| / tan(half height angle). `margin` > 1 leaves room around it.
 * @param {any} box a three.js Box3
 * @param {any} direction a three.js Vector3
 * @param {{fov: number, aspect: number, up: unknown}} camera a perspective camera
 * @param {number} [margin]
 */
export function fitDistance(box, direction, camera, margin = 1.1) {
  const center = box.getCenter(new THREE.Vector3());
  const forward = direction.clone().negate();
  const right = new THREE.Vector3().crossVectors(forward, camera.up).normalize();
  const up = new THREE.Vector3().crossVectors(right, forward).normalize();
  const tanV = Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2);
  const tanH = tanV * camera.aspect;
  let distance = 0;
  for (let corner = 0; corner < 8; corner++) {
    const v = new THREE.Vector3(corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y,
      corner & 4 ? box.max.z : box.min.z).sub(center);
    const along = v.dot(direction);
    distance = Math.max(distance, along + Math.abs(v.dot(right)) / tanH, along + Math.abs(v.dot(up)) / tanV);
  }
  return distance * margin;
}
