// The timeline under the 3D view. Top lane: the music's onset curve and the beats (red), which can be corrected
// here (drag a beat, double-click to add one, right-click or alt-click one to remove it), with the dancers'
// counts (bar numbers at the downbeats, each beat's count when zoomed in). Bottom lane: the
// selected take's global and local energy with the prime thresholds (dashed), candidates (grey ticks: global
// above, local below) and keyposes (green). Click or drag elsewhere to scrub; the wheel zooms around the pointer,
// and so do two fingers pinching (the canvas takes every touch: touch-action none, so a drag never pans or goes back).
// Reads the state; seeking and beat corrections go out through onSeek and onEditBeats.
import { StateEvent } from '../app-state.js';
import { addBeat, moveBeat, nearestBeat, removeBeat } from '../beats/beat-grid-edits.js';
import { onLanguageChanged, t } from '../i18n/i18n.js';

const COLORS = {
  bg: '#101317', grid: '#232932', curve: '#9fb0c4', global: '#c9a0ff', local: '#58c4c9', candidate: '#9aa3ad',
  keypose: '#5fd38d', beat: '#ff5a5a', head: '#4fb3ff', text: '#8d96a5', bar: '#ffd166', count: '#ffb3b3',
};
const GRAB_PX = 6;

/**
 * @typedef {import('../core/boundary').BeatGrid} BeatGrid
 * @typedef {import('../app-state.js').Curve} Curve
 * @typedef {[number, number]} Span seconds [start, end]
 * @typedef {(seconds: number) => number} ToX
 */

export class TimelineView {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {import('../app-state.js').AppState} state
   * @param {{onSeek: (seconds: number) => void, onEditBeats: (grid: BeatGrid) => void}} actions
   */
  constructor(canvas, state, { onSeek, onEditBeats }) {
    this.canvas = canvas;
    this.state = state;
    this.onSeek = onSeek;
    this.onEditBeats = onEditBeats;
    /** @type {Curve | null} the top lane's curve: value i at start + i / rate seconds; label its legend key */
    this.curve = null;
    /** @type {Span} visible seconds; end 0 = whole duration */
    this.view = [0, 0];
    /** @type {{index: number, grid: BeatGrid} | null} while a beat is dragged */
    this.dragBeat = null;
    /** @type {BeatGrid | null} the dragged grid as it would be */
    this.preview = null;
    /** @type {{index: number, time: number, bar: number, count: number, text: string}[]} the bar and count labels last drawn (for tests) */
    this.drawnCounts = [];
    for (const e of [StateEvent.TIME, StateEvent.BEATS, StateEvent.MUSIC, StateEvent.TAKES, StateEvent.KEYPOSES,
      StateEvent.SELECTION, StateEvent.KEYPOSE_OPTIONS, StateEvent.COUNTS]) {
      state.on(e, () => this.draw());
    }
    state.on(StateEvent.TAKES, () => { this.view = [0, 0]; });
    new ResizeObserver(() => this.draw()).observe(canvas);
    onLanguageChanged(() => this.draw());

    let scrubbing = false;
    /** @type {Map<number, number>} pointerId → clientX of each finger down */
    const touches = new Map();
    /** @type {{distance: number, centre: number} | null} the last two-finger move */
    let pinch = null;
    const fingerSpread = () => {
      const [a, b] = [...touches.values()];
      return { distance: Math.max(1, Math.abs(a - b)), centre: (a + b) / 2 };
    };
    canvas.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      canvas.setPointerCapture(e.pointerId);
      if (e.pointerType === 'touch') touches.set(e.pointerId, e.clientX);
      if (touches.size === 2) {  // a second finger: the gesture is a pinch, not a scrub or a beat drag
        scrubbing = false;
        this.dragBeat = null;
        this.preview = null;
        pinch = fingerSpread();
        return;
      }
      const beat = this.beatUnder(e);
      const grid = this.state.beats;
      if (beat >= 0 && grid && e.altKey) {
        this.onEditBeats(removeBeat(grid, beat));
      } else if (beat >= 0 && grid) {
        this.dragBeat = { index: beat, grid };
      } else {
        scrubbing = true;
        this.seekTo(e);
      }
    });
    canvas.addEventListener('pointermove', (e) => {
      if (touches.has(e.pointerId)) touches.set(e.pointerId, e.clientX);
      if (pinch && touches.size === 2) {
        const now = fingerSpread();
        this.zoomAround(now.centre, pinch.distance / now.distance);
        pinch = now;
      } else if (pinch) {
        // one finger of a pinch lifted: the other does nothing until it lifts too
      } else if (this.dragBeat) {
        this.preview = moveBeat(this.dragBeat.grid, this.dragBeat.index, this.timeAt(e.clientX));
        this.draw();
      } else if (scrubbing) {
        this.seekTo(e);
      } else {
        canvas.style.cursor = this.beatUnder(e) >= 0 ? 'ew-resize' : 'pointer';
      }
    });
    const release = (/** @type {PointerEvent} */ e, /** @type {boolean} */ cancelled) => {
      touches.delete(e.pointerId);
      if (pinch) {
        if (!touches.size) pinch = null;
        return;
      }
      scrubbing = false;
      if (this.dragBeat && this.preview && !cancelled) this.onEditBeats(this.preview);
      this.dragBeat = null;
      this.preview = null;
      if (cancelled) this.draw();
    };
    canvas.addEventListener('pointerup', (e) => release(e, false));
    canvas.addEventListener('pointercancel', (e) => release(e, true));
    canvas.addEventListener('dblclick', (e) => {
      if (!this.inBeatLane(e) || !this.state.beats || this.beatUnder(e) >= 0) return;
      this.onEditBeats(addBeat(this.state.beats, this.timeAt(e.clientX)));
    });
    canvas.addEventListener('contextmenu', (e) => {
      const beat = this.beatUnder(e);
      if (beat < 0 || !this.state.beats) return;
      e.preventDefault();
      this.onEditBeats(removeBeat(this.state.beats, beat));
    });
    canvas.addEventListener('wheel', (e) => this.zoom(e), { passive: false });
  }

  /** @param {Curve | null} curve */
  setCurve(curve) {
    this.curve = curve;
    this.draw();
  }

  /** @returns {Span} */
  visible() {
    const end = this.view[1] > this.view[0] ? this.view[1] : this.state.duration || 1;
    return [this.view[0], end];
  }

  /** @param {number} clientX */
  timeAt(clientX) {
    const r = this.canvas.getBoundingClientRect();
    const [a, b] = this.visible();
    return a + ((clientX - r.left) / r.width) * (b - a);
  }

  /** The on-page x of a time (for tests and overlays). */
  /** @param {number} seconds */
  clientXOf(seconds) {
    const r = this.canvas.getBoundingClientRect();
    const [a, b] = this.visible();
    return r.left + ((seconds - a) / (b - a)) * r.width;
  }

  /** @param {MouseEvent} e */
  inBeatLane(e) {
    const r = this.canvas.getBoundingClientRect();
    return e.clientY - r.top < (r.height - 14) / 2;
  }

  /** @param {MouseEvent} e */
  beatUnder(e) {
    if (!this.state.beats || !this.inBeatLane(e)) return -1;
    const r = this.canvas.getBoundingClientRect();
    const [a, b] = this.visible();
    return nearestBeat(this.state.beats, this.timeAt(e.clientX), (GRAB_PX / r.width) * (b - a));
  }

  /** @param {MouseEvent} e */
  seekTo(e) {
    this.onSeek(Math.max(0, this.timeAt(e.clientX)));
  }

  /** @param {WheelEvent} e */
  zoom(e) {
    e.preventDefault();
    this.zoomAround(e.clientX, Math.exp(e.deltaY * 0.002));
  }

  /** Scales the visible span by `factor` (> 1 shows more), keeping the time under `clientX` in place. */
  /** @param {number} clientX @param {number} factor */
  zoomAround(clientX, factor) {
    const duration = this.state.duration || 1;
    const [a, b] = this.visible();
    const at = this.timeAt(clientX);
    const span = Math.min(duration, Math.max(0.5, (b - a) * factor));
    const start = Math.min(Math.max(0, at - ((at - a) / (b - a)) * span), duration - span);
    this.view = span >= duration ? [0, 0] : [start, start + span];
    this.draw();
  }

  /**
   * A high percentile (not the maximum, so one loud onset does not flatten the rest) of the visible values.
   * Value i is at start + i / rate seconds.
   * @param {Float32Array} values @param {number} rate @param {Span} span @param {number} [start]
   */
  static scaleOf(values, rate, [a, b], start = 0) {
    const i0 = Math.max(0, Math.floor((a - start) * rate));
    const i1 = Math.min(values.length - 1, Math.ceil((b - start) * rate));
    if (i1 <= i0) return 1;
    const sorted = Array.from(values.subarray(i0, i1 + 1)).sort((p, q) => p - q);
    return Math.max(1e-12, sorted[Math.floor(0.98 * (sorted.length - 1))]);
  }

  /**
   * A curve in the lane [top, top + height], `max` at the lane's top; value i at start + i / rate seconds.
   * @param {CanvasRenderingContext2D} g @param {Float32Array} values @param {number} rate @param {ToX} x @param {Span} span
   * @param {number} top @param {number} height @param {number} max @param {string} color @param {number} [start]
   */
  drawCurve(g, values, rate, x, [a, b], top, height, max, color, start = 0) {
    const i0 = Math.max(0, Math.floor((a - start) * rate));
    const i1 = Math.min(values.length - 1, Math.ceil((b - start) * rate));
    if (i1 <= i0) return;
    const y = this.laneY(top, height, max);
    g.strokeStyle = color;
    g.lineWidth = window.devicePixelRatio || 1;
    g.beginPath();
    for (let i = i0; i <= i1; i++) {
      const at = x(start + i / rate);
      if (i === i0) g.moveTo(at, y(values[i])); else g.lineTo(at, y(values[i]));
    }
    g.stroke();
  }

  /** @param {number} top @param {number} height @param {number} max @returns {ToX} */
  laneY(top, height, max) {
    const dpr = window.devicePixelRatio || 1;
    return (v) => top + height - 2 * dpr - Math.min(1, v / max) * (height - 6 * dpr);
  }

  draw() {
    const c = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(c.clientWidth * dpr));
    const h = Math.max(1, Math.round(c.clientHeight * dpr));
    if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
    const g = c.getContext('2d');
    if (!g) return;
    g.fillStyle = COLORS.bg;
    g.fillRect(0, 0, w, h);
    const range = this.visible();
    const [a, b] = range;
    const x = (/** @type {number} */ time) => ((time - a) / (b - a)) * w;

    // Seconds grid.
    g.font = `${11 * dpr}px system-ui, sans-serif`;
    const step = b - a > 60 ? 10 : b - a > 20 ? 5 : 1;
    for (let s = Math.ceil(a / step) * step; s <= b; s += step) {
      g.fillStyle = COLORS.grid;
      g.fillRect(x(s), 0, dpr, h);
      g.fillStyle = COLORS.text;
      g.fillText(t('studio:timeline.seconds', { seconds: s }), x(s) + 3 * dpr, h - 4 * dpr);
    }

    const axis = 14 * dpr;  // room for the seconds labels
    const lane = (h - axis) / 2;
    if (this.curve) {
      const { values, rate, start = 0 } = this.curve;
      const max = TimelineView.scaleOf(values, rate, range, start);
      this.drawCurve(g, values, rate, x, range, 0, lane, max, COLORS.curve, start);
    }
    const analysis = this.state.selectedKeyposes;
    if (analysis) this.drawEnergy(g, analysis, x, range, lane, dpr);

    const beats = this.preview ?? this.state.beats;
    if (beats) {
      g.fillStyle = COLORS.beat;
      g.globalAlpha = 0.8;
      for (const t of beats.times) if (t >= a && t <= b) g.fillRect(x(t) - dpr / 2, 0, dpr * (this.preview ? 2 : 1), lane);
      g.globalAlpha = 1;
    }
    this.drawCounts(g, beats, x, range, lane, dpr);
    this.drawLegend(g, w, lane, dpr);

    g.fillStyle = COLORS.head;
    g.fillRect(x(this.state.time) - dpr, 0, 2 * dpr, h);
  }

  /**
   * The dancers' counts on the beat lane: each downbeat's bar number (every 2nd, 4th… bar when zoomed out, so
   * that they stay apart), and every beat's count when the beats are far enough apart to read them.
   * @param {CanvasRenderingContext2D} g @param {BeatGrid | null} beats @param {ToX} x @param {Span} span
   * @param {number} lane @param {number} dpr
   */
  drawCounts(g, beats, x, [a, b], lane, dpr) {
    this.drawnCounts = [];
    const counts = this.state.counts;
    if (!beats || this.preview || !counts || counts.beats !== beats || beats.times.length < 2) return;
    const beatPx = (x(beats.times[beats.times.length - 1]) - x(beats.times[0])) / (beats.times.length - 1);
    const barPx = beatPx * counts.meter.beatsPerBar;
    let every = 1;
    while (barPx * every < 28 * dpr) every *= 2;
    const showCounts = beatPx >= 16 * dpr;
    g.font = `600 ${10 * dpr}px system-ui, sans-serif`;
    for (let i = 0; i < beats.times.length; i++) {
      const t = beats.times[i];
      if (t < a || t > b) continue;
      const bar = counts.bars[i];
      const count = counts.counts[i];
      let text = '';
      if (count === 1 && bar % every === 0) {
        text = String(bar);
        g.fillStyle = COLORS.bar;
        g.fillRect(x(t) - dpr, 0, 2 * dpr, lane * 0.25);
        g.fillText(text, x(t) + 3 * dpr, 24 * dpr);  // below the legend's first row
      } else if (showCounts) {
        text = String(count);
        g.fillStyle = COLORS.count;
        g.fillText(text, x(t) + 3 * dpr, lane - 4 * dpr);
      }
      if (text) this.drawnCounts.push({ index: i, time: t, bar, count, text });
    }
  }

  /**
   * @param {CanvasRenderingContext2D} g @param {import('../app-state.js').KeyposeAnalysis} analysis @param {ToX} x
   * @param {Span} range @param {number} lane @param {number} dpr
   */
  drawEnergy(g, { energy, candidates, keyposes }, x, range, lane, dpr) {
    // Both curves share one scale (threshold units), so the dashed prime thresholds read against either.
    const max = Math.max(TimelineView.scaleOf(energy.global, energy.fps, range), TimelineView.scaleOf(energy.local, energy.fps, range));
    this.drawCurve(g, energy.local, energy.fps, x, range, lane, lane, max, COLORS.local);
    this.drawCurve(g, energy.global, energy.fps, x, range, lane, lane, max, COLORS.global);
    const y = this.laneY(lane, lane, max);
    const options = this.state.keyposeOptions;
    g.setLineDash([4 * dpr, 4 * dpr]);
    g.lineWidth = dpr;
    for (const [threshold, color] of /** @type {[number, string][]} */ ([[options.globalPrime, COLORS.global], [options.localPrime, COLORS.local]])) {
      g.strokeStyle = color;
      g.beginPath();
      g.moveTo(0, y(threshold));
      g.lineTo(g.canvas.width, y(threshold));
      g.stroke();
    }
    g.setLineDash([]);
    g.fillStyle = COLORS.candidate;
    for (const f of candidates.global) g.fillRect(x(f / energy.fps) - dpr / 2, lane, dpr, lane * 0.2);
    for (const f of candidates.local) g.fillRect(x(f / energy.fps) - dpr / 2, lane + lane * 0.8, dpr, lane * 0.2);
    g.fillStyle = COLORS.keypose;
    for (const k of keyposes) g.fillRect(x(k.frame / energy.fps) - dpr, lane, 2 * dpr, lane);
  }

  /** @param {CanvasRenderingContext2D} g @param {number} w @param {number} lane @param {number} dpr */
  drawLegend(g, w, lane, dpr) {
    /** @type {[string, string, number][]} label, colour, row */
    const items = [[t(this.curve?.label ?? 'studio:timeline.onset'), COLORS.curve, 0], [t('studio:timeline.beats'), COLORS.beat, 0]];
    if (this.state.selectedKeyposes) {
      items.push([t('studio:timeline.globalEnergy'), COLORS.global, 1], [t('studio:timeline.localEnergy'), COLORS.local, 1],
        [t('studio:timeline.candidates'), COLORS.candidate, 1], [t('studio:timeline.keyposes'), COLORS.keypose, 1]);
    }
    g.font = `${10 * dpr}px system-ui, sans-serif`;
    const cursor = [w - 8 * dpr, w - 8 * dpr];
    for (const [label, color, row] of items.reverse()) {
      const width = g.measureText(label).width;
      cursor[row] -= width;
      g.fillStyle = color;
      g.fillText(label, cursor[row], row * lane + 12 * dpr);
      cursor[row] -= 12 * dpr;
    }
  }
}
