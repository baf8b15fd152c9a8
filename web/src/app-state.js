// The one mutable state of the app. Views subscribe to named change events and never call the worker.
import defaults from '@shared/defaults.json';
import { distinctName } from './distinct-name.js';

/**
 * @typedef {import('./core/boundary').BeatGrid} BeatGrid
 * @typedef {import('./core/boundary').Meter} Meter
 * @typedef {import('./core/boundary').ExtractKeyposesResult} KeyposeAnalysis the core's energy, candidates and keyposes of a take
 * @typedef {import('./ui/message-text.js').Message | string} MessageContent a message, or text from outside the page
 * @typedef {{values: Float32Array, rate: number, start?: number, label: string}} Curve a timeline lane's curve
 */

/**
 * A take as the app keeps it: the core's facts (take-from-core.js) and what the page adds beside them (its file,
 * its mapping, its own beats when opened without music, a demo performer's truth, a video's facts).
 * @typedef {{
 *   id: number, name: string, fileName: string, source: string, format: string, fps: number, fpsAssumed: boolean,
 *   frameCount: number, durationS: number, positions: Float32Array, found: Uint8Array, synthesized: Uint8Array,
 *   filledShare: number, labels: string[], unit: string, upAxis: string, warnings: string[],
 *   nameMessage?: import('./ui/message-text.js').Message | null, mapping?: import('./core/boundary').BodyMapping,
 *   file?: File & {signature?: string}, signature?: string, withoutMusic?: boolean, ownBeats?: BeatGrid | null, ownMeter?: Meter,
 *   motionCurve?: Curve, demoPerformer?: number, referenceKeyposes?: {times: ArrayLike<number>, label: string},
 *   [extra: string]: unknown,
 * }} Take
 * @typedef {{name: string, source: string, samples: Float32Array, sampleRate: number, durationS: number, startS?: number}} Music
 * @typedef {{beats: BeatGrid, meter: {beatsPerBar: number, downbeatPhase: number, confidence?: number, chosen?: boolean,
 *   estimated?: Meter | null}, choice?: unknown, bars: Int32Array, counts: Int32Array}} Counts
 * @typedef {{id: number, level: 'error' | 'warning' | 'info', text: MessageContent}} StatusMessage
 * @typedef {{start?: number, end?: number}} MarkedCycle a dance cycle the user marked, one end or both (frames)
 * @typedef {(typeof StateEvent)[keyof typeof StateEvent]} StateEventName
 * @typedef {{beats: BeatGrid, performers: {keyposes: {times_s: number[], frames: number[]}}[]}} DemoTruth the synthesiser's
 *   truth JSON (synth/truth_json) with its beat grid: each performer's keyposes
 */

export const StateEvent = Object.freeze({
  TAKES: 'takes',           // takes added, removed or replaced
  SELECTION: 'selection',   // the selected take changed
  MUSIC: 'music',           // music loaded or removed
  BEATS: 'beats',           // beat grid changed
  TIME: 'time',             // playback position changed
  PLAYING: 'playing',       // play/pause or speed changed
  MESSAGES: 'messages',     // status messages changed
  BUSY: 'busy',             // long work started, progressed or ended
  KEYPOSES: 'keyposes',     // a take's energy, candidates and keyposes changed
  KEYPOSE_OPTIONS: 'keyposeOptions',  // the keypose thresholds or weights changed
  COMPARE: 'compare',       // the performer compared with the selected one changed
  CYCLES: 'cycles',         // a dance cycle marked by the user changed
  TAKE_NAMES: 'takeNames',  // a take was renamed
  COUNTS: 'counts',         // the meter or the bar/count of the beats changed
  EIGEN: 'eigen',           // the session's eigen analysis (session/eigen-analysis.js) changed status, model or shown take
});

/**
 * The method's thresholds (section 2.3.3) in the app's option names, from shared/defaults.json (the file the core
 * embeds, so both start from the same numbers); the worker takes them as they are.
 * @type {Readonly<Required<import('./core/boundary').KeyposeOptions>>}
 */
export const DEFAULT_KEYPOSE_OPTIONS = Object.freeze({
  ...defaults.keypose, weights: /** @type {'uniform' | 'mass'} */ (defaults.keypose.weights),
  method: /** @type {'energy' | 'optimal'} */ (defaults.keypose.method),
});

/** The threshold values the sweep varies (the method's figures 2.27–2.30), from shared/defaults.json. */
export const DEFAULT_SWEEP = Object.freeze({
  primes: Object.freeze([...defaults.sweep.primes]),
  heightsAtBasePrime: Object.freeze([...defaults.sweep.heightsAtBasePrime]),
});

export class AppState {
  constructor() {
    /** @type {Take[]} */
    this.takes = [];
    /** @type {number | null} */
    this.selectedTakeId = null;
    /** @type {Music | null} */
    this.music = null;
    /** @type {BeatGrid | null} the selected take's grid (its music's, or its own from motion) */
    this.beats = null;
    /** @type {BeatGrid | null} the music's, shared by the takes opened with music */
    this.musicBeats = null;
    /** @type {Meter | null} the meter the core found in the music */
    this.musicMeter = null;
    /** @type {Counts | null} state.beats as counted */
    this.counts = null;
    /** @type {Counts | null} the same for the compared take's own grid, when it is not state.beats (beats from its motion) */
    this.compareCounts = null;
    this.time = 0;              // seconds
    this.playing = false;
    this.speed = 1;
    /** @type {StatusMessage[]} */
    this.messages = [];
    /** @type {{label: MessageContent} | null} while long work runs */
    this.busy = null;
    /** @type {Required<import('./core/boundary').KeyposeOptions>} */
    this.keyposeOptions = { ...DEFAULT_KEYPOSE_OPTIONS };
    /** @type {BeatGrid | null} the grid the tracker found, kept so that user edits can be undone */
    this.trackedBeats = null;
    /** @type {DemoTruth | null} the built-in demo's ground truth, else null */
    this.demoTruth = null;
    /** @type {number | null} a second performer whose keyposes are shown beside the selected one's */
    this.compareTakeId = null;
    /** @type {Map<number, MarkedCycle>} take id → a dance cycle the user marked (else the core's rule) */
    this.cycles = new Map();
    /** @type {Map<number, KeyposeAnalysis>} */
    this.keyposes = new Map();
    /** @type {Map<string, Set<(state: AppState) => void>>} */
    this.listeners = new Map();
    this.nextMessageId = 1;
  }

  /**
   * @param {StateEventName} event
   * @param {(state: AppState) => void} listener
   * @returns {() => void} stops listening
   */
  on(event, listener) {
    let listeners = this.listeners.get(event);
    if (!listeners) this.listeners.set(event, (listeners = new Set()));
    listeners.add(listener);
    return () => { listeners.delete(listener); };
  }

  /** @param {StateEventName} event */
  emit(event) {
    for (const listener of this.listeners.get(event) ?? []) listener(this);
  }

  get duration() {
    const motion = Math.max(0, ...this.takes.map((t) => t.durationS));
    return Math.max(motion, this.music?.durationS ?? 0);
  }

  get selectedTake() {
    return this.takes.find((t) => t.id === this.selectedTakeId) ?? null;
  }

  /**
   * The grid a take's keyposes use: its own from motion when it was opened without music, else the music's.
   * @param {Take | null | undefined} take
   */
  beatsFor(take) {
    return take?.withoutMusic ? take.ownBeats ?? null : this.musicBeats;
  }

  /**
   * The meter the core found for a take's grid: its motion's when it has no music, else the music's.
   * @param {Take | null | undefined} take
   */
  meterFor(take) {
    return take?.withoutMusic ? take.ownMeter ?? null : this.musicMeter;
  }

  /**
   * The bar and count of every beat of `counts.beats` (web/src/beats/beat-counter.js).
   * @param {Counts | null} counts
   * @param {{compared?: boolean}} [options] compared: the compared take's own grid, not the selected take's
   */
  setCounts(counts, { compared = false } = {}) {
    if (compared) this.compareCounts = counts;
    else this.counts = counts;
    this.emit(StateEvent.COUNTS);
  }

  /**
   * The counts of a take's own grid (the selected take's, or the compared one's), or null when not counted.
   * @param {Take | null | undefined} take
   * @returns {Counts | null}
   */
  countsFor(take) {
    const beats = this.beatsFor(take);
    return [this.counts, this.compareCounts].find((c) => c && beats && c.beats === beats) ?? null;
  }

  /** @param {Take[]} takes */
  setTakes(takes) {
    this.takes = takes;
    if (!takes.some((t) => t.id === this.selectedTakeId)) this.selectedTakeId = takes[0]?.id ?? null;
    this.emit(StateEvent.TAKES);
    this.emit(StateEvent.SELECTION);
    this.showSelectedBeats();
  }

  /** @param {number} id @param {string} name */
  renameTake(id, name) {
    const take = this.takes.find((t) => t.id === id);
    if (!take || !name.trim() || take.name === name.trim()) return;
    take.name = name.trim();
    take.nameMessage = null;  // the user's own name stays whatever the language
    this.emit(StateEvent.TAKE_NAMES);
  }

  showSelectedBeats() {
    const beats = this.selectedTake ? this.beatsFor(this.selectedTake) : this.musicBeats;
    if (beats === this.beats) return;
    this.beats = beats;
    this.emit(StateEvent.BEATS);
  }

  /**
   * Adds a take, its name told apart from the takes' already open (see distinctName).
   * @param {Take} take
   */
  addTake(take) {
    take.name = distinctName(take.name, this.takes.map((t) => t.name));
    this.setTakes([...this.takes, take]);
  }

  /** @param {number} id */
  removeTake(id) {
    this.setTakes(this.takes.filter((t) => t.id !== id));
  }

  /** @param {number | null} id */
  select(id) {
    if (this.selectedTakeId === id) return;
    this.selectedTakeId = id;
    this.emit(StateEvent.SELECTION);
    this.showSelectedBeats();
  }

  /** @param {Music | null} music */
  setMusic(music) {
    this.music = music;
    this.emit(StateEvent.MUSIC);
  }

  /**
   * The selected take's grid (a tracked, corrected or tapped one): its own if it has no music, else the music's.
   * @param {BeatGrid | null} beats
   */
  setBeats(beats) {
    const take = this.selectedTake;
    if (take?.withoutMusic) take.ownBeats = beats;
    else this.musicBeats = beats;
    this.beats = beats;
    this.emit(StateEvent.BEATS);
  }

  /**
   * The tracker's grid, kept apart from the current one (which the user may have corrected).
   * @param {BeatGrid | null} beats
   */
  setTrackedBeats(beats) {
    this.trackedBeats = beats;
  }

  /** @param {import('./core/boundary').KeyposeOptions} changes */
  setKeyposeOptions(changes) {
    this.keyposeOptions = { ...this.keyposeOptions, ...changes };
    this.emit(StateEvent.KEYPOSE_OPTIONS);
  }

  /**
   * Marks (or with null forgets) a take's dance cycle; a half-marked cycle ({start} or {end}) waits for the other end.
   * @param {number} takeId
   * @param {MarkedCycle | null} cycle
   */
  setCycle(takeId, cycle) {
    if (cycle) this.cycles.set(takeId, cycle);
    else this.cycles.delete(takeId);
    this.emit(StateEvent.CYCLES);
  }

  /** @param {number | null} takeId */
  setCompare(takeId) {
    this.compareTakeId = takeId;
    this.emit(StateEvent.COMPARE);
  }

  /** @param {number} seconds */
  setTime(seconds) {
    const t = Math.min(Math.max(0, seconds), this.duration);
    if (t === this.time) return;
    this.time = t;
    this.emit(StateEvent.TIME);
  }

  /** @param {boolean} playing */
  setPlaying(playing) {
    if (this.playing === playing) return;
    this.playing = playing;
    this.emit(StateEvent.PLAYING);
  }

  /** @param {number} speed */
  setSpeed(speed) {
    this.speed = speed;
    this.emit(StateEvent.PLAYING);
  }

  /**
   * `text`: a message {key, values}, shown in the current language (a plain string is shown as it is).
   * @param {StatusMessage['level']} level
   * @param {MessageContent} text
   */
  report(level, text) {
    this.messages = [...this.messages, { id: this.nextMessageId++, level, text }].slice(-20);
    this.emit(StateEvent.MESSAGES);
  }

  /** @param {number} id */
  dismiss(id) {
    this.messages = this.messages.filter((m) => m.id !== id);
    this.emit(StateEvent.MESSAGES);
  }

  /** @param {number} takeId @param {KeyposeAnalysis} analysis */
  setKeyposes(takeId, analysis) {
    this.keyposes.set(takeId, analysis);
    this.emit(StateEvent.KEYPOSES);
  }

  clearKeyposes() {
    this.keyposes.clear();
    this.emit(StateEvent.KEYPOSES);
  }

  get selectedKeyposes() {
    return this.selectedTakeId === null ? null : this.keyposes.get(this.selectedTakeId) ?? null;
  }

  /** @param {{label: MessageContent} | null} busy */
  setBusy(busy) {
    this.busy = busy;
    this.emit(StateEvent.BUSY);
  }
}
