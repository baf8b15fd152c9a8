// A small line chart of precision and recall against one threshold (the method's figures 2.27–2.30), with the
// current value of the threshold marked.
import { t } from '../i18n/i18n.js';
import { messageText } from '../ui/message-text.js';

const COLORS = { bg: '#101317', axis: '#3a414d', text: '#8d96a5', precision: '#4fb3ff', recall: '#ff9f43', current: '#5fd38d' };

/**
 * `label`: the threshold's axis, a message (drawn in the current language).
 * @param {HTMLCanvasElement} canvas
 * @param {{points: {x: number, precision: number, recall: number}[], label: import('../ui/message-text.js').Message | string, current?: number | null}} plot
 */
export function drawSweepPlot(canvas, { points, label: labelMessage, current }) {
  const label = messageText(labelMessage);
  const dpr = window.devicePixelRatio || 1;
  const w = Math.round(canvas.clientWidth * dpr) || 256;
  const h = Math.round(canvas.clientHeight * dpr) || 140;
  canvas.width = w;
  canvas.height = h;
  const g = canvas.getContext('2d');
  if (!g) return;
  g.fillStyle = COLORS.bg;
  g.fillRect(0, 0, w, h);
  const pad = { left: 30 * dpr, right: 8 * dpr, top: 8 * dpr, bottom: 26 * dpr };
  const xs = points.map((p) => p.x);
  const [x0, x1] = [Math.min(...xs), Math.max(...xs)];
  const x = (/** @type {number} */ v) => pad.left + ((v - x0) / Math.max(1e-9, x1 - x0)) * (w - pad.left - pad.right);
  const y = (/** @type {number} */ v) => h - pad.bottom - v * (h - pad.top - pad.bottom);

  g.font = `${10 * dpr}px system-ui, sans-serif`;
  g.fillStyle = COLORS.text;
  g.strokeStyle = COLORS.axis;
  g.lineWidth = dpr;
  for (const v of [0, 0.5, 1]) {
    g.beginPath();
    g.moveTo(pad.left, y(v));
    g.lineTo(w - pad.right, y(v));
    g.stroke();
    g.fillText(v.toFixed(1), 4 * dpr, y(v) + 3 * dpr);
  }
  for (const v of [x0, (x0 + x1) / 2, x1]) g.fillText(v.toFixed(1), x(v) - 8 * dpr, h - 12 * dpr);
  g.fillText(label, w / 2 - g.measureText(label).width / 2, h - 2 * dpr);

  if (typeof current === 'number' && Number.isFinite(current)) {
    g.strokeStyle = COLORS.current;
    g.setLineDash([3 * dpr, 3 * dpr]);
    g.beginPath();
    g.moveTo(x(current), pad.top);
    g.lineTo(x(current), h - pad.bottom);
    g.stroke();
    g.setLineDash([]);
  }
  for (const key of /** @type {const} */ (['precision', 'recall'])) {
    g.strokeStyle = COLORS[key];
    g.lineWidth = 2 * dpr;
    g.beginPath();
    points.forEach((p, i) => (i ? g.lineTo(x(p.x), y(p[key])) : g.moveTo(x(p.x), y(p[key]))));
    g.stroke();
  }
  g.fillStyle = COLORS.precision;
  // The legend from the right: recall, then precision before it, however long the words are in the language.
  const recall = t('keyposes:accuracy.recall');
  const precision = t('keyposes:accuracy.precision');
  const recallX = w - pad.right - g.measureText(recall).width - 4 * dpr;
  g.fillText(precision, recallX - g.measureText(precision).width - 10 * dpr, pad.top + 10 * dpr);
  g.fillStyle = COLORS.recall;
  g.fillText(recall, recallX, pad.top + 10 * dpr);
}
