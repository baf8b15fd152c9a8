// The 3D view: every take's 33 markers and bones, a floor grid and an orbit camera (three.js).
// Reads the state (takes, time, selection); never calls the worker.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { StateEvent } from '../app-state.js';
import { MARKER_COUNT } from '../body-model.js';
import { performerColor } from './performer-colors.js';
import { poseCenter, SkeletonFigure } from './skeleton-figure.js';
import { fitToContainer, renderOnDemand } from './render-on-demand.js';
import { boundsOverTakes, fitDistance, smoothingShare } from './camera-framing.js';

const LANE_SPACING_M = 1.6;
const FOLLOW_TAU_S = 0.25;   // the following camera closes 63 % of the gap to the dancer in this time: no jitter
const FOLLOW_SNAP_M = 1e-4;  // closer than this, the camera stops gliding (and stops asking for frames)

/** @typedef {import('../app-state.js').Take} Take */

export class StageView {
  /** @param {HTMLElement} container @param {import('../app-state.js').AppState} state */
  constructor(container, state) {
    this.container = container;
    this.state = state;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    container.appendChild(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color('#14171c');
    // Z up like the core's data.
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.05, 200);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(0, -7, 2.6);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0, 0.9);
    this.controls.update();

    const grid = new THREE.GridHelper(20, 20, '#3b4452', '#262c35');
    grid.rotation.x = Math.PI / 2;  // GridHelper lies in XZ; our floor is XY
    this.scene.add(grid);
    this.scene.add(new THREE.HemisphereLight('#ffffff', '#334', 2.2));
    const sun = new THREE.DirectionalLight('#ffffff', 1.5);
    sun.position.set(3, -4, 8);
    this.scene.add(sun);

    /** @type {{take: Take, figure: SkeletonFigure, shift: any}[]} shift: a three.js Vector3 (untyped here) */
    this.figures = [];
    this.following = false;    // the camera follows the selected take's root (set by setFollow)
    /** @type {number | null} when the following camera last moved */
    this.lastFollowMs = null;
    /** @type {(() => void) | null} made on the first render request */
    this.renderSoon = null;

    state.on(StateEvent.TAKES, () => this.rebuild());
    state.on(StateEvent.SELECTION, () => this.highlight());
    state.on(StateEvent.TIME, () => this.requestRender());
    new ResizeObserver(() => this.resize()).observe(container);
    this.controls.addEventListener('change', () => this.requestRender());
    this.resize();
  }

  rebuild() {
    for (const f of this.figures) {
      this.scene.remove(f.figure.group);
      f.figure.dispose();
    }
    const takes = this.state.takes;
    this.figures = takes.map((take, index) => {
      const figure = new SkeletonFigure(performerColor(index));
      this.scene.add(figure.group);
      // Performers captured separately stand in lanes side by side, each centred on its own start.
      const lane = new THREE.Vector3((index - (takes.length - 1) / 2) * LANE_SPACING_M, 0, 0);
      const start = poseCenter(take.positions, 0);
      return { take, figure, shift: lane.sub(new THREE.Vector3(start.x, start.y, 0)) };
    });
    this.highlight();
    this.frameAll();
  }

  frameAll() {
    const width = Math.max(2, this.figures.length * LANE_SPACING_M);
    const distance = Math.max(4.5, width * 0.85);
    this.camera.position.set(0, -distance, 0.9 + distance * 0.22);
    this.controls.target.set(0, 0, 0.9);
    this.controls.update();
    this.requestRender();
  }

  highlight() {
    const selected = this.state.selectedTakeId;
    for (const f of this.figures) {
      const dim = selected !== null && f.take.id !== selected && this.figures.length > 1;
      f.figure.setOpacity(dim ? 0.35 : 1);
    }
    this.requestRender();
  }

  /** The frame of a take shown at the current time (held at the last frame after its end). @param {Take} take */
  frameOf(take) {
    return Math.min(take.frameCount - 1, Math.max(0, Math.floor(this.state.time * take.fps + 1e-6)));
  }

  updateFigures() {
    for (const f of this.figures) f.figure.setPose(f.take.positions, this.frameOf(f.take), f.shift);
  }

  resize() {
    if (fitToContainer(this.renderer, this.camera, this.container)) this.requestRender();
  }

  requestRender() {
    this.renderSoon ??= renderOnDemand(() => {
      this.updateFigures();
      this.followStep(performance.now());
      this.renderer.render(this.scene, this.camera);
    });
    this.renderSoon();
  }

  /** Follow the selected dancer (on) or leave the camera where it is (off, the default). */
  /** @param {boolean} on */
  setFollow(on) {
    this.following = on;
    this.lastFollowMs = null;
    this.requestRender();
  }

  /** One glide of the camera's target towards the selected take's root (waist centre). */
  /** @param {number} nowMs */
  followStep(nowMs) {
    const f = this.figures.find((x) => x.take.id === this.state.selectedTakeId) ?? this.figures[0];
    if (!this.following || !f) return;
    const root = poseCenter(f.take.positions, this.frameOf(f.take)).add(f.shift);
    const gap = root.sub(this.controls.target);
    const dt = this.lastFollowMs === null ? 0 : Math.min(0.1, (nowMs - this.lastFollowMs) / 1000);
    this.lastFollowMs = nowMs;
    const step = gap.length() < FOLLOW_SNAP_M ? gap : gap.clone().multiplyScalar(smoothingShare(dt, FOLLOW_TAU_S));
    // Target and camera move together, so the user's orbit angle and distance are kept.
    this.controls.target.add(step);
    this.camera.position.add(step);
    this.controls.update();
    if (gap.length() >= FOLLOW_SNAP_M) this.requestRender();
  }

  /** Frame every performer's markers over the whole take, seen from the current direction; stops following. */
  fitEveryone() {
    if (this.figures.length === 0) return;
    this.following = false;
    const box = boundsOverTakes(this.figures);
    const direction = this.camera.position.clone().sub(this.controls.target).normalize();
    const center = box.getCenter(new THREE.Vector3());
    this.controls.target.copy(center);
    this.camera.position.copy(center).addScaledVector(direction, fitDistance(box, direction, this.camera));
    this.controls.update();
    this.requestRender();
  }

  /** Where a world point is on the canvas now, in CSS pixels from its top left (for tests and overlays). */
  /** @param {any} point a three.js Vector3 */
  toScreen(point) {
    const ndc = point.clone().project(this.camera);
    return { x: ((ndc.x + 1) / 2) * this.container.clientWidth, y: ((1 - ndc.y) / 2) * this.container.clientHeight };
  }

  /** Every take's markers on the canvas now (CSS pixels), as drawn: [{takeId, points: [{x, y}]}]. */
  markersOnScreen() {
    return this.figures.map((f) => {
      const base = this.frameOf(f.take) * MARKER_COUNT * 3;
      const p = f.take.positions;
      const points = [];
      for (let m = 0; m < MARKER_COUNT; m++) {
        points.push(this.toScreen(new THREE.Vector3(p[base + 3 * m], p[base + 3 * m + 1], p[base + 3 * m + 2]).add(f.shift)));
      }
      return { takeId: f.take.id, points };
    });
  }

  /** The on-screen position of a take's waist centre now (for tests and overlays). */
  /** @param {number} takeId */
  waistScreenPosition(takeId) {
    const f = this.figures.find((x) => x.take.id === takeId);
    if (!f) return null;
    return poseCenter(f.take.positions, this.frameOf(f.take)).add(f.shift);
  }
}
