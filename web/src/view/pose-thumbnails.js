// Pictures of single poses (a keypose strip, a printable sheet): one small off-screen three.js renderer draws a
// skeleton from the front, centred on its waist, and hands back a canvas the caller copies from.
import * as THREE from 'three';
import { poseCenter, SkeletonFigure } from './skeleton-figure.js';

export class PoseThumbnails {
  constructor() {
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true, alpha: false });
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight('#ffffff', '#334', 2.4));
    this.camera = new THREE.PerspectiveCamera(30, 0.75, 0.05, 50);
    this.camera.up.set(0, 0, 1);
    /** @type {SkeletonFigure | null} */
    this.figure = null;
    /** @type {string | null} */
    this.color = null;
  }

  /** Draws frame `frame` of `positions` (#frames·99) and returns the renderer's canvas (valid until the next call). */
  /**
   * @param {Float32Array} positions
   * @param {number} frame
   * @param {{color: string, width: number, height: number, background?: string}} look
   */
  draw(positions, frame, { color, width, height, background = '#1b2028' }) {
    if (this.color !== color) {
      if (this.figure) {
        this.scene.remove(this.figure.group);
        this.figure.dispose();
      }
      this.figure = new SkeletonFigure(color, { markerRadius: 0.03 });
      this.scene.add(this.figure.group);
      this.color = color;
    }
    const figure = /** @type {SkeletonFigure} made above for this colour */ (this.figure);
    const c = poseCenter(positions, frame);
    figure.setPose(positions, frame, new THREE.Vector3(-c.x, -c.y, 0));
    this.scene.background = new THREE.Color(background);
    this.renderer.setPixelRatio(1);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    // From the front, slightly above, far enough for raised arms and a wide step.
    this.camera.position.set(0.9, -5.2, 1.4);
    this.camera.lookAt(0, 0, Math.max(0.5, c.z * 0.95));
    this.renderer.render(this.scene, this.camera);
    return this.renderer.domElement;
  }

  dispose() {
    this.figure?.dispose();
    this.renderer.dispose();
  }
}
