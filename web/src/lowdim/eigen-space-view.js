// The eigen space (dissertation figures 3.2-3.4): the eigen keyposes of every performer's cycle as points in
// the prototype's first three coordinates, coloured by their place in the cycle; the selected performer's eigen
// motion as a curve through them, with the current frame marked. Rotatable (OrbitControls).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { createViewRenderer, fitToContainer, renderOnDemand } from '../view/render-on-demand.js';

const CURVE_COLOR = '#ff5a5a';
const AXIS_COLORS = ['#ff6b6b', '#5fd38d', '#4fb3ff'];

/**
 * The colour of keypose `order` of a cycle with `count` keyposes (evenly spread hues).
 * @param {number} order
 * @param {number} count
 */
export function keyposeOrderColor(order, count) {
  return new THREE.Color().setHSL((order / Math.max(1, count)) * 0.85, 0.75, 0.6);
}

export class EigenSpaceView {
  /** @param {HTMLElement} container */
  constructor(container) {
    this.container = container;
    /** @type {(() => void) | null} made on the first render request */
    this.renderSoon = null;
    this.scale = 1;  // data units to the unit sphere (set with the data)
    this.renderer = createViewRenderer('lowdim-canvas');
    container.append(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color('#101317');
    this.scene.add(new THREE.HemisphereLight('#ffffff', '#334', 2.4));
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(2.2, -2.6, 1.6);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.requestRender());
    this.content = new THREE.Group();  // scaled so that the data fills a unit sphere
    this.scene.add(this.content);
    this.scene.add(this.axes());
    this.marker = new THREE.Mesh(new THREE.SphereGeometry(0.045, 16, 12), new THREE.MeshStandardMaterial({ color: '#ffffff' }));
    this.scene.add(this.marker);
    this.curvePoints = null;
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  axes() {
    const group = new THREE.Group();
    AXIS_COLORS.forEach((color, axis) => {
      const end = new THREE.Vector3().setComponent(axis, 1.15);
      const geometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), end]);
      group.add(new THREE.Line(geometry, new THREE.LineBasicMaterial({ color })));
    });
    return group;
  }

  /**
   * @param {{points: Float32Array, take: Int32Array, order: Int32Array}} keyposes eigen keyposes (#·3)
   * @param {Float32Array} curve the selected take's eigen motion (#frames·3)
   * @param {number} selectedTake index of that take (its keyposes are drawn larger)
   */
  setData(keyposes, curve, selectedTake) {
    this.clear();
    this.marker.visible = true;
    const count = keyposes.order.length;
    const perCycle = Math.max(1, ...keyposes.order) + 1;
    const points = new THREE.InstancedMesh(new THREE.SphereGeometry(1, 12, 8), new THREE.MeshStandardMaterial({ roughness: 0.6 }), count);
    // Scale: the farthest point of the keyposes or the curve from the mean pose (the origin) at radius 1.
    let radius = 1e-9;
    for (const array of [keyposes.points, curve]) {
      for (let i = 0; i < array.length; i += 3) radius = Math.max(radius, Math.hypot(array[i], array[i + 1], array[i + 2]));
    }
    this.scale = 1 / radius;
    const m = new THREE.Matrix4();
    for (let i = 0; i < count; i++) {
      const r = keyposes.take[i] === selectedTake ? 0.06 : 0.035;
      m.makeScale(r, r, r).setPosition(...this.scaled(keyposes.points, i));
      points.setMatrixAt(i, m);
      points.setColorAt(i, keyposeOrderColor(keyposes.order[i], perCycle));
    }
    points.instanceMatrix.needsUpdate = true;
    if (points.instanceColor) points.instanceColor.needsUpdate = true;
    this.content.add(points);

    const vertices = [];
    for (let f = 0; f < curve.length / 3; f++) vertices.push(new THREE.Vector3(...this.scaled(curve, f)));
    if (vertices.length > 1) vertices.push(vertices[0].clone());  // one cycle: close the loop
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(vertices), new THREE.LineBasicMaterial({ color: CURVE_COLOR }));
    this.content.add(line);
    this.curvePoints = curve;
    this.controls.target.set(0, 0, 0);
    this.controls.update();
    this.requestRender();
  }

  clear() {
    for (const child of [...this.content.children]) {
      this.content.remove(child);
      child.geometry?.dispose();
      child.material?.dispose();
    }
    this.curvePoints = null;
    this.marker.visible = false;
    this.requestRender();
  }

  /** @param {Float32Array} array @param {number} index @returns {[number, number, number]} */
  scaled(array, index) {
    return [array[3 * index] * this.scale, array[3 * index + 1] * this.scale, array[3 * index + 2] * this.scale];
  }

  /** Marks frame `frame` of the curve. @param {number} frame */
  setFrame(frame) {
    if (!this.curvePoints || 3 * frame + 2 >= this.curvePoints.length) return;
    this.marker.position.set(...this.scaled(this.curvePoints, frame));
    this.requestRender();
  }

  resize() {
    if (fitToContainer(this.renderer, this.camera, this.container)) this.requestRender();
  }

  requestRender() {
    this.renderSoon ??= renderOnDemand(() => this.renderer.render(this.scene, this.camera));
    this.renderSoon();
  }
}

export { AXIS_COLORS, CURVE_COLOR };
