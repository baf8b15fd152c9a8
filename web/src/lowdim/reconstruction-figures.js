// The original cycle and its rebuilds with 1..6 dimensions side by side (dissertation figure 1.3): a row of
// keypose-based rebuilds above a row of uniform-based ones, the original at the right of each row, all posed
// at the same frame of the cycle. One three.js canvas, an orthographic front view so that the HTML labels
// line up with the columns.
import * as THREE from 'three';
import { localize } from '../i18n/i18n.js';
import { bodyModel, centerMarkers } from '../body-model.js';
import { poseCenter, SkeletonFigure } from '../view/skeleton-figure.js';
import { boneLengthDeviations } from './limb-lengths.js';
import { createViewRenderer, renderOnDemand } from '../view/render-on-demand.js';

const COLUMN_SPACING_M = 1.05;
const ROW_SPACING_M = 2.15;
const STRETCH_COLOR = new THREE.Color('#ff5a5a');
/** A limb is marked when its rebuilt length departs from the body model's by more than this share. */
export const STRETCH_LIMIT = 0.1;
export const ROW_COLORS = { keypose: '#4fb3ff', uniform: '#ff9f43', original: '#e6e9ee' };

// The normalised poses have the body centre at the origin; figures stand on a floor this far below it.
const WAIST_HEIGHT_M = centerMarkers.reduce((sum, m) => sum + bodyModel.markers[m].rest[2], 0) / centerMarkers.length;

/**
 * @typedef {'keypose' | 'uniform'} Row a row of rebuilt figures
 * @typedef {{original: Float32Array, keypose: Float32Array[], uniform: Float32Array[], dims: number[]}} CycleData
 * @typedef {import('../view/skeleton-figure.js').SkeletonFigure} Figure
 */
/** @type {readonly Row[]} */
const ROWS = ['keypose', 'uniform'];

export class ReconstructionFigures {
  /** @param {HTMLElement} container an element with a size; the canvas and the labels go inside it */
  constructor(container) {
    this.container = container;
    /** @type {(() => void) | null} made on the first render request */
    this.renderSoon = null;
    this.renderer = createViewRenderer('lowdim-canvas');
    this.labels = document.createElement('div');
    this.labels.className = 'lowdim-figure-labels';
    container.append(this.renderer.domElement, this.labels);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color('#14171c');
    this.scene.add(new THREE.HemisphereLight('#ffffff', '#334', 2.2));
    const sun = new THREE.DirectionalLight('#ffffff', 1.5);
    sun.position.set(3, -6, 8);
    this.scene.add(sun);
    this.camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.1, 100);
    this.camera.up.set(0, 0, 1);

    this.focusPanel = new THREE.Mesh(new THREE.PlaneGeometry(COLUMN_SPACING_M * 0.96, ROW_SPACING_M + 2.1),
      new THREE.MeshBasicMaterial({ color: '#1f2a36' }));
    this.focusPanel.rotation.x = Math.PI / 2;  // the plane faces the camera (-Y)
    this.focusPanel.position.set(0, 3, (ROW_SPACING_M + 1.9) / 2);
    this.scene.add(this.focusPanel);
    this.scene.add(this.floorLines());

    /** @type {Record<Row, Figure[]>} a figure per dims entry */
    this.rows = { keypose: [], uniform: [] };
    this.originals = [new SkeletonFigure(ROW_COLORS.original), new SkeletonFigure(ROW_COLORS.original)];
    for (const f of this.originals) this.scene.add(f.group);
    /** @type {CycleData | null} */
    this.data = null;
    this.frame = 0;
    this.focus = 0;
    this.markStretched = false;
    /** @type {Record<Row, number[]>} stretched bones of each figure at the frame drawn */
    this.stretchedCounts = { keypose: [], uniform: [] };
    this.deviations = new Float64Array(bodyModel.markers.length);

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  /** @param {number} column @param {number} columns */
  columnX(column, columns) {
    return (column - (columns - 1) / 2) * COLUMN_SPACING_M;
  }

  /** @param {Row} row */
  rowZ(row) {
    return row === 'keypose' ? ROW_SPACING_M : 0;
  }

  floorLines() {
    const half = 3.8 * COLUMN_SPACING_M;
    const points = [];
    for (const row of ROWS) {
      const z = this.rowZ(row);
      points.push(new THREE.Vector3(-half, 0, z), new THREE.Vector3(half, 0, z));
    }
    return new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(points),
      new THREE.LineBasicMaterial({ color: '#3b4452' }));
  }

  /**
   * @param {{original: Float32Array, keypose: Float32Array[], uniform: Float32Array[], dims: number[]}} data one
   *   take's cycle from lowDim
   */
  setData(data) {
    this.data = data;
    for (const f of this.originals) f.group.visible = true;
    for (const row of ROWS) {
      for (const f of this.rows[row]) {
        this.scene.remove(f.group);
        f.dispose();
      }
      this.rows[row] = data.dims.map(() => {
        const figure = new SkeletonFigure(ROW_COLORS[row]);
        this.scene.add(figure.group);
        return figure;
      });
    }
    this.layoutLabels();
    this.applyFocus();
    this.requestRender();
  }

  /** Nothing to show (no takes): only the floor stays. */
  clear() {
    this.data = null;
    for (const row of ROWS) {
      for (const f of this.rows[row]) {
        this.scene.remove(f.group);
        f.dispose();
      }
      this.rows[row] = [];
    }
    for (const f of this.originals) f.group.visible = false;
    this.labels.replaceChildren();
    this.requestRender();
  }

  /** @param {number} frame */
  setFrame(frame) {
    this.frame = frame;
    this.requestRender();
  }

  /** Highlights the pair (keypose and uniform) of dims entry `index`. @param {number} index */
  setFocus(index) {
    this.focus = index;
    this.applyFocus();
    this.requestRender();
  }

  /** @param {boolean} on */
  setMarkStretched(on) {
    this.markStretched = on;
    if (!on) for (const row of ROWS) for (const f of this.rows[row]) f.setBoneColors(null);
    this.requestRender();
  }

  applyFocus() {
    if (!this.data) return;
    const columns = this.data.dims.length + 1;
    for (const row of ROWS) {
      this.rows[row].forEach((f, i) => f.setOpacity(i === this.focus ? 1 : 0.45));
    }
    this.focusPanel.position.x = this.columnX(this.focus, columns);
    for (const [i, label] of [...this.labels.querySelectorAll('.lowdim-column-label')].entries()) {
      label.classList.toggle('focused', i === this.focus);
    }
  }

  layoutLabels() {
    if (!this.data) return;
    const columns = this.data.dims.length + 1;
    const names = [...this.data.dims.map((d) => `${d}D`), null];  // null: the original's column
    const make = (/** @type {string | null} */ text, /** @type {string} */ className, /** @type {{x: number, z: number}} */ world) => {
      const label = document.createElement('span');
      label.className = className;
      if (text === null || text.includes(':')) localize(label, { text: text ?? 'lowdim:original' });  // a key: follows the language
      else label.textContent = text;
      label.dataset.x = String(world.x);
      label.dataset.z = String(world.z);
      return label;
    };
    const top = this.rowZ('keypose') + WAIST_HEIGHT_M + 1.0;
    const items = names.map((n, i) => make(n, 'lowdim-column-label', { x: this.columnX(i, columns), z: top }));
    const left = this.columnX(0, columns) - COLUMN_SPACING_M * 0.5;
    items.push(make('lowdim:row.keypose', 'lowdim-row-label keypose', { x: left, z: this.rowZ('keypose') + WAIST_HEIGHT_M }));
    items.push(make('lowdim:row.uniform', 'lowdim-row-label uniform', { x: left, z: this.rowZ('uniform') + WAIST_HEIGHT_M }));
    this.labels.replaceChildren(...items);
    this.placeLabels();
  }

  placeLabels() {
    const { clientWidth: w, clientHeight: h } = this.container;
    const v = new THREE.Vector3();
    for (const label of /** @type {HTMLCollectionOf<HTMLElement>} */ (this.labels.children)) {
      v.set(Number(label.dataset.x), 0, Number(label.dataset.z)).project(this.camera);
      label.style.left = `${((v.x + 1) / 2) * w}px`;
      label.style.top = `${((1 - v.y) / 2) * h}px`;
    }
  }

  resize() {
    const { clientWidth: w, clientHeight: h } = this.container;
    if (!w || !h) return;
    this.renderer.setSize(w, h, false);
    // Fit the 7 columns and 2 rows (with room for the labels) into the canvas.
    const width = 7.6 * COLUMN_SPACING_M;
    const height = 2 * ROW_SPACING_M + 0.6;
    const aspect = w / h;
    const halfW = (width / height > aspect ? width : height * aspect) / 2;
    const halfH = halfW / aspect;
    const centerZ = (ROW_SPACING_M + 2.0) / 2;
    Object.assign(this.camera, { left: -halfW, right: halfW, top: halfH, bottom: -halfH });
    this.camera.position.set(0, -20, centerZ + 2.2);
    this.camera.lookAt(0, 0, centerZ);
    this.camera.updateProjectionMatrix();
    this.camera.updateMatrixWorld();
    this.placeLabels();
    this.requestRender();
  }

  requestRender() {
    this.renderSoon ??= renderOnDemand(() => {
      this.pose();
      this.renderer.render(this.scene, this.camera);
    });
    this.renderSoon();
  }

  /**
   * Each figure stands in its own place: its own waist centre moved onto its column and row.
   * @param {Figure} figure
   * @param {Float32Array} positions
   * @param {number} column
   * @param {number} columns
   * @param {Row} row
   */
  poseFigure(figure, positions, column, columns, row) {
    const c = poseCenter(positions, this.frame);
    figure.setPose(positions, this.frame,
      new THREE.Vector3(this.columnX(column, columns) - c.x, -c.y, this.rowZ(row) + WAIST_HEIGHT_M));
  }

  pose() {
    const data = this.data;
    if (!data) return;
    const columns = data.dims.length + 1;
    for (const row of ROWS) {
      this.rows[row].forEach((figure, i) => {
        this.poseFigure(figure, data[row][i], i, columns, row);
        if (this.markStretched) this.colorStretched(figure, data[row][i], row, i);
      });
    }
    this.poseFigure(this.originals[0], data.original, columns - 1, columns, 'keypose');
    this.poseFigure(this.originals[1], data.original, columns - 1, columns, 'uniform');
  }

  /** @param {Figure} figure @param {Float32Array} positions @param {Row} row @param {number} index */
  colorStretched(figure, positions, row, index) {
    const deviations = boneLengthDeviations(positions, this.frame, this.deviations);
    let count = 0;
    const colors = Array.from(deviations, (d) => {
      if (Math.abs(d) <= STRETCH_LIMIT) return null;
      count++;
      return STRETCH_COLOR;
    });
    figure.setBoneColors(colors);
    this.stretchedCounts[row][index] = count;
  }
}
