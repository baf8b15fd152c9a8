// Drawing a three.js view only when something changed: many requests in one frame become one render, and a
// resize fits the renderer and the camera to the container.
import * as THREE from 'three';

/**
 * Returns request(): calls `draw` once in the next animation frame, however often it is requested before.
 * @param {() => void} draw
 * @returns {() => void}
 */
export function renderOnDemand(draw) {
  let pending = false;
  return () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      draw();
    });
  };
}

/**
 * Sizes the renderer to the container and the camera's aspect to match; false while the container is hidden.
 * @param {{setSize: (width: number, height: number, updateStyle: boolean) => void}} renderer a three.js WebGLRenderer
 * @param {{aspect: number, updateProjectionMatrix: () => void}} camera a three.js PerspectiveCamera
 * @param {HTMLElement} container
 */
export function fitToContainer(renderer, camera, container) {
  const { clientWidth: w, clientHeight: h } = container;
  if (!w || !h) return false;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  return true;
}

/**
 * The renderer of a view's canvas: antialiased, at most 2 pixels per CSS pixel, its picture kept for PNG export.
 * @param {string} className
 */
export function createViewRenderer(className) {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
  renderer.domElement.className = className;
  return renderer;
}
