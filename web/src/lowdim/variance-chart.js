// The variance plot (dissertation figure 3.6): ρ(K′), the share of the total variance the first K′
// components cover (eq. 3.10), for the keypose-based and the uniform-based prototype, on a 2D canvas.

import { t } from '../i18n/i18n.js';

const STYLE = { keypose: '#4fb3ff', uniform: '#ff9f43', axis: '#8d96a5', grid: '#262c35', text: '#e6e9ee' };
const MAX_SHOWN_DIMS = 10;

/**
 * Draws ρ for K′ = 1..n (n at most MAX_SHOWN_DIMS) of both prototypes into `canvas` (sized by CSS).
 * @param {HTMLCanvasElement} canvas
 * @param {{keypose: Float64Array, uniform: Float64Array}} variance
 * @param {number} focusDims the K′ the dimensions slider is on (marked)
 */
export function drawVarianceChart(canvas, variance, focusDims) {
  const dpr = Math.min(window.devicePixelRatio || 1, 2);
  const w = canvas.clientWidth;
  const h = canvas.clientHeight;
  if (!w || !h) return;
  canvas.width = Math.round(w * dpr);
  canvas.height = Math.round(h * dpr);
  const g = canvas.getContext('2d');
  if (!g) return;
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, w, h);
  const n = Math.min(MAX_SHOWN_DIMS, variance.keypose.length, variance.uniform.length);
  if (n < 1) return;
  const box = { left: 46, right: w - 8, top: 8, bottom: h - 30 };
  const x = (/** @type {number} */ k) => box.left + ((k - 1) / Math.max(1, n - 1)) * (box.right - box.left);
  // The y axis starts below the smaller ρ(1), on a tick, so that the curves are not squeezed at the top.
  const lowest = Math.min(variance.keypose[0], variance.uniform[0]);
  const step = lowest >= 0.5 ? 0.1 : 0.2;
  const steps = Math.max(1, Math.ceil((1 - lowest) / step + 1e-9));
  const floor = Math.max(0, 1 - steps * step);
  const y = (/** @type {number} */ rho) => box.bottom - ((rho - floor) / (1 - floor)) * (box.bottom - box.top);

  g.font = '11px system-ui, sans-serif';
  g.lineWidth = 1;
  g.textBaseline = 'middle';
  g.textAlign = 'right';
  for (let i = 0; i <= steps; i++) {
    const tick = floor + i * step;
    g.strokeStyle = STYLE.grid;
    g.beginPath();
    g.moveTo(box.left, y(tick));
    g.lineTo(box.right, y(tick));
    g.stroke();
    g.fillStyle = STYLE.axis;
    g.fillText(`${Math.round(tick * 100)}%`, box.left - 4, y(tick));
  }
  g.textAlign = 'center';
  g.textBaseline = 'top';
  for (let k = 1; k <= n; k++) g.fillText(String(k), x(k), box.bottom + 3);
  g.fillText(t('lowdim:variance.axis'), (box.left + box.right) / 2, box.bottom + 16);
  g.save();
  g.translate(9, (box.top + box.bottom) / 2);
  g.rotate(-Math.PI / 2);
  g.textBaseline = 'middle';
  g.fillText('ρ', 0, 0);
  g.restore();

  if (focusDims >= 1 && focusDims <= n) {
    g.strokeStyle = '#3b4452';
    g.setLineDash([3, 3]);
    g.beginPath();
    g.moveTo(x(focusDims), box.top);
    g.lineTo(x(focusDims), box.bottom);
    g.stroke();
    g.setLineDash([]);
  }
  for (const name of /** @type {const} */ (['uniform', 'keypose'])) {
    const values = variance[name];
    g.strokeStyle = STYLE[name];
    g.fillStyle = STYLE[name];
    g.lineWidth = 2;
    g.beginPath();
    for (let k = 1; k <= n; k++) (k === 1 ? g.moveTo : g.lineTo).call(g, x(k), y(values[k - 1]));
    g.stroke();
    for (let k = 1; k <= n; k++) {
      g.beginPath();
      g.arc(x(k), y(values[k - 1]), 2.5, 0, 2 * Math.PI);
      g.fill();
    }
  }
  // Legend, bottom right inside the plot.
  g.textBaseline = 'middle';
  /** @type {const} */ (['keypose', 'uniform']).forEach((name, i) => {
    const ly = box.bottom - 26 + i * 14;
    g.fillStyle = STYLE[name];
    g.fillRect(box.right - 64, ly - 1, 12, 3);
    g.fillStyle = STYLE.text;
    g.textAlign = 'left';
    g.fillText(t(`lowdim:row.${name}`), box.right - 48, ly);
  });
}

/**
 * The chart as text (for its aria-label): ρ per K′ of both prototypes, in %.
 * @param {{keypose: Float64Array, uniform: Float64Array}} variance
 */
export function describeVariance(variance) {
  const n = Math.min(MAX_SHOWN_DIMS, variance.keypose.length, variance.uniform.length);
  const list = (/** @type {Float64Array} */ values) => Array.from(values.slice(0, n), (v, i) => `${i + 1}: ${(100 * v).toFixed(1)} %`).join(', ');
  return t('lowdim:variance.described', { keypose: list(variance.keypose), uniform: list(variance.uniform) });
}
