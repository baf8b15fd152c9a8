// The three skeletons of an A/B trial in one three.js scene: the original in the middle lane, the two
// reconstructions left and right, all posed from the same clock. One WebGL renderer serves every trial of the
// page (browsers allow only a few live contexts), its canvas moved into each trial's element.
import * as THREE from 'three';
import { poseCenter, SkeletonFigure } from '../view/skeleton-figure.js';

const LANE_SPACING_M = 1.5;
/** @type {any} */
let sharedRenderer = null;  // a THREE.WebGLRenderer (three.js is untyped here: declare module 'three')

function renderer() {
  if (!sharedRenderer) {
    sharedRenderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    sharedRenderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    sharedRenderer.domElement.className = 'motion-stage-canvas';
  }
  return sharedRenderer;
}

/** Lowest marker height over every frame, so that each figure stands on the floor. */
/** @param {Float32Array} positions */
function lowestZ(positions) {
  let min = Infinity;
  for (let i = 2; i < positions.length; i += 3) min = Math.min(min, positions[i]);
  return Number.isFinite(min) ? min : 0;
}

export class MotionStage {
  /**
   * @param {HTMLElement} container
   * @param {{positions: Float32Array, color: string}[]} lanes left to right; each #frames·99 (a single frame
   *   is a still pose)
   */
  constructor(container, lanes) {
    this.container = container;
    this.renderer = renderer();
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color('#f3f1ec');
    this.camera = new THREE.PerspectiveCamera(32, 1, 0.05, 100);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(0, -8, 1.3);  // until the first resize frames the lanes
    this.camera.lookAt(0, 0, 1.0);
    this.scene.add(new THREE.HemisphereLight('#ffffff', '#8a8478', 2.4));
    const sun = new THREE.DirectionalLight('#ffffff', 1.4);
    sun.position.set(2, -5, 7);
    this.scene.add(sun);
    const floor = new THREE.Mesh(new THREE.CircleGeometry(1, 48), new THREE.MeshStandardMaterial({ color: '#e2ded5', roughness: 1 }));
    this.floor = floor;
    this.lanes = lanes.map((lane, i) => {
      const x = (i - (lanes.length - 1) / 2) * LANE_SPACING_M;
      const disc = floor.clone();
      disc.scale.set(0.55, 0.55, 1);
      disc.position.set(x, 0, 0);
      this.scene.add(disc);
      const figure = new SkeletonFigure(lane.color, { markerRadius: 0.026 });
      this.scene.add(figure.group);
      const start = poseCenter(lane.positions, 0);
      const shift = new THREE.Vector3(x - start.x, -start.y, -lowestZ(lane.positions));
      return { figure, positions: lane.positions, frames: lane.positions.length / 99, shift };
    });
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.resize();
  }

  /** The longest lane's frame count (the cycle). */
  get frameCount() {
    return Math.max(...this.lanes.map((l) => l.frames));
  }

  /** Poses every lane at `frame` (a still lane keeps its one pose) and draws; a frame outside a lane is its nearest. */
  /** @param {number} frame */
  render(frame) {
    this.lastFrame = frame;
    for (const lane of this.lanes) lane.figure.setPose(lane.positions, Math.max(0, Math.min(Math.floor(frame), lane.frames - 1)), lane.shift);
    this.renderer.render(this.scene, this.camera);
  }

  resize() {
    const { clientWidth: w, clientHeight: h } = this.container;
    if (!w || !h) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    // As close as keeps the three lanes (and a figure's height, with room for the labels) in view.
    const tanHalf = Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2));
    const width = LANE_SPACING_M * 2 + 1.3;
    const height = 2.5;
    const distance = Math.max(width / (2 * tanHalf * this.camera.aspect), height / (2 * tanHalf));
    this.camera.position.set(0, -distance, 1.3);
    this.camera.lookAt(0, 0, 1.0);
    this.camera.updateProjectionMatrix();
    this.render(this.lastFrame ?? 0);
  }

  dispose() {
    this.resizeObserver.disconnect();
    for (const lane of this.lanes) lane.figure.dispose();
    this.floor.material.dispose();
    this.floor.geometry.dispose();
    this.renderer.domElement.remove();
  }
}
