// One body-model skeleton in three.js: 33 marker spheres and the bones between them, posed from a frame of
// body positions (#frames·99, metres, Z up). Used by every view that draws a performer.
import * as THREE from 'three';
import { bones, centerMarkers, MARKER_COUNT } from '../body-model.js';

const sphere = new THREE.SphereGeometry(1, 10, 8);
const matrix = new THREE.Matrix4();

/**
 * The waist centre (mean of the waist markers) of one frame.
 * @param {Float32Array} positions #frames·99
 * @param {number} frame
 * @param {any} [out] a three.js Vector3 (three.js is untyped here, core/vite-imports.d.ts)
 */
export function poseCenter(positions, frame, out = new THREE.Vector3()) {
  const base = frame * MARKER_COUNT * 3;
  out.set(0, 0, 0);
  for (const m of centerMarkers) out.add({ x: positions[base + 3 * m], y: positions[base + 3 * m + 1], z: positions[base + 3 * m + 2] });
  return out.divideScalar(centerMarkers.length);
}

export class SkeletonFigure {
  /** @param {string | number} color @param {{markerRadius?: number}} [options] */
  constructor(color, { markerRadius = 0.022 } = {}) {
    this.color = new THREE.Color(color);
    this.markerRadius = markerRadius;
    this.group = new THREE.Group();
    this.markers = new THREE.InstancedMesh(sphere, new THREE.MeshStandardMaterial({ color: this.color, roughness: 0.5 }), MARKER_COUNT);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(bones.length * 6), 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(bones.length * 6), 3));
    this.bones = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true }));
    this.group.add(this.markers, this.bones);
    this.setBoneColors(null);
  }

  /**
   * Poses the figure at `frame` of `positions`, moved by `offset` if given.
   * @param {Float32Array} positions
   * @param {number} frame
   * @param {{x: number, y: number, z: number} | null} [offset]
   */
  setPose(positions, frame, offset = null) {
    const base = frame * MARKER_COUNT * 3;
    const dx = offset?.x ?? 0;
    const dy = offset?.y ?? 0;
    const dz = offset?.z ?? 0;
    const at = (/** @type {number} */ m) => /** @type {[number, number, number]} */ [positions[base + 3 * m] + dx, positions[base + 3 * m + 1] + dy, positions[base + 3 * m + 2] + dz];
    const r = this.markerRadius;
    for (let m = 0; m < MARKER_COUNT; m++) {
      const [x, y, z] = at(m);
      matrix.makeScale(r, r, r).setPosition(x, y, z);
      this.markers.setMatrixAt(m, matrix);
    }
    this.markers.instanceMatrix.needsUpdate = true;
    this.markers.computeBoundingSphere();
    const c = poseCenter(positions, frame);
    /** @type {[number, number, number]} */
    const center = [c.x + dx, c.y + dy, c.z + dz];
    const lines = this.bones.geometry.attributes.position;
    bones.forEach(([parent, child], i) => {
      lines.setXYZ(2 * i, ...(parent < 0 ? center : at(parent)));
      lines.setXYZ(2 * i + 1, ...at(child));
    });
    lines.needsUpdate = true;
    this.bones.geometry.computeBoundingSphere();
  }

  /**
   * One colour per bone (in body-model bone order), or null for the figure's own colour everywhere.
   * @param {({r: number, g: number, b: number} | null)[] | null} colors
   */
  setBoneColors(colors) {
    const attribute = this.bones.geometry.attributes.color;
    bones.forEach((_, i) => {
      const c = colors?.[i] ?? this.color;
      attribute.setXYZ(2 * i, c.r, c.g, c.b);
      attribute.setXYZ(2 * i + 1, c.r, c.g, c.b);
    });
    attribute.needsUpdate = true;
  }

  /** @param {number} opacity */
  setOpacity(opacity) {
    for (const material of [this.markers.material, this.bones.material]) {
      material.opacity = opacity;
      material.transparent = opacity < 1;
    }
  }

  dispose() {
    this.markers.material.dispose();
    this.markers.dispose();
    this.bones.geometry.dispose();
    this.bones.material.dispose();
  }
}
