// The timeline under the 3D view: the music's onset curve (top lane), the selected take's global energy with its
// candidates (grey) and keyposes (green) (bottom lane), the beats (red) and the playhead.
// Click or drag to scrub; the wheel zooms around the pointer. Reads the state; the scrub goes through onSeek.
import { StateEvent } from '../app-state.js';

const COLORS = { bg: '#101317', grid: '#232932', curve: '#9fb0c4', energy: '#c9a0ff', candidate: '#9aa3ad', keypose: '#5fd38d', beat: '#ff5a5a', head: '#4fb3ff', text: '#8d96a5' };

export class TimelineView {
  constructor(canvas, state, { onSeek }) {
    this.canvas = canvas;
    this.state = state;
    this.onSeek = onSeek;
    this.curve = null;     // {values: Float32Array, rate: Hz, label}
    this.view = [0, 0];    // visible seconds [start, end]; end 0 = whole duration
    for (const e of [StateEvent.TIME, StateEvent.BEATS, StateEvent.MUSIC, StateEvent.TAKES, StateEvent.KEYPOSES, StateEvent.SELECTION]) {
      state.on(e, () => this.draw());
    }
    state.on(StateEvent.TAKES, () => { this.view = [0, 0]; });
    new ResizeObserver(() => this.draw()).observe(canvas);

    let dragging = false;
    canvas.addEventListener('pointerdown', (e) => {
      dragging = true;
      canvas.setPointerCapture(e.pointerId);
      this.seekTo(e);
    });
    canvas.addEventListener('pointermove', (e) => dragging && this.seekTo(e));
    canvas.addEventListener('pointerup', () => { dragging = false; });
    canvas.addEventListener('wheel', (e) => this.zoom(e), { passive: false });
  }

  setCurve(curve) {
    this.curve = curve;
    this.draw();
  }

  visible() {
    const end = this.view[1] > this.view[0] ? this.view[1] : this.state.duration || 1;
    return [this.view[0], end];
  }

  timeAt(clientX) {
    const r = this.canvas.getBoundingClientRect();
    const [a, b] = this.visible();
    return a + ((clientX - r.left) / r.width) * (b - a);
  }

  seekTo(e) {
    this.onSeek(Math.max(0, this.timeAt(e.clientX)));
  }

  zoom(e) {
    e.preventDefault();
    const duration = this.state.duration || 1;
    const [a, b] = this.visible();
    const at = this.timeAt(e.clientX);
    const factor = Math.exp(e.deltaY * 0.002);
    const span = Math.min(duration, Math.max(0.5, (b - a) * factor));
    const start = Math.min(Math.max(0, at - ((at - a) / (b - a)) * span), duration - span);
    this.view = span >= duration ? [0, 0] : [start, start + span];
    this.draw();
  }

  /** A curve in the lane [top, top + height], scaled to a high percentile of what is visible. */
  drawCurve(g, values, rate, x, [a, b], top, height, color) {
    const i0 = Math.max(0, Math.floor(a * rate));
    const i1 = Math.min(values.length - 1, Math.ceil(b * rate));
    if (i1 <= i0) return;
    // A high percentile, not the maximum, so that one loud onset does not flatten the rest.
    const sorted = Array.from(values.subarray(i0, i1 + 1)).sort((p, q) => p - q);
    const max = Math.max(1e-12, sorted[Math.floor(0.98 * (sorted.length - 1))]);
    const dpr = window.devicePixelRatio || 1;
    g.strokeStyle = color;
    g.lineWidth = dpr;
    g.beginPath();
    for (let i = i0; i <= i1; i++) {
      const py = top + height - 2 * dpr - Math.min(1, values[i] / max) * (height - 6 * dpr);
      if (i === i0) g.moveTo(x(i / rate), py); else g.lineTo(x(i / rate), py);
    }
    g.stroke();
  }

  draw() {
    const c = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(c.clientWidth * dpr));
    const h = Math.max(1, Math.round(c.clientHeight * dpr));
    if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
    const g = c.getContext('2d');
    g.fillStyle = COLORS.bg;
    g.fillRect(0, 0, w, h);
    const [a, b] = this.visible();
    const x = (t) => ((t - a) / (b - a)) * w;

    // Seconds grid.
    g.fillStyle = COLORS.text;
    g.font = `${11 * dpr}px system-ui, sans-serif`;
    const step = b - a > 60 ? 10 : b - a > 20 ? 5 : 1;
    for (let s = Math.ceil(a / step) * step; s <= b; s += step) {
      g.fillStyle = COLORS.grid;
      g.fillRect(x(s), 0, dpr, h);
      g.fillStyle = COLORS.text;
      g.fillText(`${s}s`, x(s) + 3 * dpr, h - 4 * dpr);
    }

    const axis = 14 * dpr;  // room for the seconds labels
    const lane = (h - axis) / 2;
    if (this.curve) this.drawCurve(g, this.curve.values, this.curve.rate, x, [a, b], 0, lane, COLORS.curve);
    const analysis = this.state.selectedKeyposes;
    if (analysis) {
      const { energy, candidates, keyposes } = analysis;
      this.drawCurve(g, energy.global, energy.fps, x, [a, b], lane, lane, COLORS.energy);
      g.fillStyle = COLORS.candidate;
      for (const f of candidates.global) g.fillRect(x(f / energy.fps) - dpr / 2, lane + lane * 0.55, dpr, lane * 0.45);
      for (const f of candidates.local) g.fillRect(x(f / energy.fps) - dpr / 2, lane + lane * 0.75, dpr, lane * 0.25);
      g.fillStyle = COLORS.keypose;
      for (const k of keyposes) g.fillRect(x(k.frame / energy.fps) - dpr, lane, 2 * dpr, lane);
    }

    const beats = this.state.beats;
    if (beats) {
      g.fillStyle = COLORS.beat;
      g.globalAlpha = 0.75;
      for (const t of beats.times) if (t >= a && t <= b) g.fillRect(x(t) - dpr / 2, 0, dpr, lane);
      g.globalAlpha = 1;
    }

    g.fillStyle = COLORS.head;
    g.fillRect(x(this.state.time) - dpr, 0, 2 * dpr, h);
  }
}
