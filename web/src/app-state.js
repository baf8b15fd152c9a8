// The one mutable state of the app. Views subscribe to named change events and never call the worker.
import defaults from '@shared/defaults.json';
import { distinctName } from './distinct-name.js';

/** @typedef {{times: Float64Array, confidence: Float64Array, tempoBpm: number, source: string}} BeatGrid */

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
    this.takes = [];            // [{id, name, fileName, format, fps, frameCount, durationS, positions: Float32Array (#frames·99), found, synthesized, filledShare, warnings, source}]
    this.selectedTakeId = null;
    this.music = null;          // {name, samples: Float32Array, sampleRate, durationS}
    this.beats = null;          // BeatGrid of the selected take (its music's, or its own from motion)
    this.musicBeats = null;     // BeatGrid of the music, shared by the takes opened with music
    this.musicMeter = null;     // the meter the core found in the music (boundary.d.ts Meter)
    this.counts = null;         // {beats, meter: {beatsPerBar, downbeatPhase, …}, bars, counts: Int32Array}: state.beats as counted
    this.time = 0;              // seconds
    this.playing = false;
    this.speed = 1;
    this.messages = [];         // [{id, level: 'error'|'warning'|'info', text}], text a message {key, values} (ui/message-text.js)
    this.busy = null;           // {label: a message} while long work runs
    this.keyposeOptions = { ...DEFAULT_KEYPOSE_OPTIONS };
    this.trackedBeats = null;   // the grid the tracker found, kept so that user edits can be undone
    this.demoTruth = null;      // the built-in demo's ground truth (beats, performers' keyposes), else null
    this.compareTakeId = null;  // a second performer whose keyposes are shown beside the selected one's
    this.cycles = new Map();    // take id → {start, end} frames: a dance cycle the user marked (else found)
    this.keyposes = new Map();  // take id → {energy: {global, local, fps}, candidates: {global, local}, keyposes: [{frame, time, beat, source}]}
    this.listeners = new Map();
    this.nextMessageId = 1;
  }

  on(event, listener) {
    if (!this.listeners.has(event)) this.listeners.set(event, new Set());
    this.listeners.get(event).add(listener);
    return () => this.listeners.get(event).delete(listener);
  }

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

  /** The grid a take's keyposes use: its own from motion when it was opened without music, else the music's. */
  beatsFor(take) {
    return take?.withoutMusic ? take.ownBeats ?? null : this.musicBeats;
  }

  /** The meter the core found for a take's grid: its motion's when it has no music, else the music's. */
  meterFor(take) {
    return take?.withoutMusic ? take.ownMeter ?? null : this.musicMeter;
  }

  /** The bar and count of every beat of `counts.beats` (web/src/beats/beat-counter.js). */
  setCounts(counts) {
    this.counts = counts;
    this.emit(StateEvent.COUNTS);
  }

  setTakes(takes) {
    this.takes = takes;
    if (!takes.some((t) => t.id === this.selectedTakeId)) this.selectedTakeId = takes[0]?.id ?? null;
    this.emit(StateEvent.TAKES);
    this.emit(StateEvent.SELECTION);
    this.showSelectedBeats();
  }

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

  /** Adds a take, its name told apart from the takes' already open (see distinctName). */
  addTake(take) {
    take.name = distinctName(take.name, this.takes.map((t) => t.name));
    this.setTakes([...this.takes, take]);
  }

  removeTake(id) {
    this.setTakes(this.takes.filter((t) => t.id !== id));
  }

  select(id) {
    if (this.selectedTakeId === id) return;
    this.selectedTakeId = id;
    this.emit(StateEvent.SELECTION);
    this.showSelectedBeats();
  }

  setMusic(music) {
    this.music = music;
    this.emit(StateEvent.MUSIC);
  }

  /** The selected take's grid (a tracked, corrected or tapped one): its own if it has no music, else the music's. */
  setBeats(beats) {
    const take = this.selectedTake;
    if (take?.withoutMusic) take.ownBeats = beats;
    else this.musicBeats = beats;
    this.beats = beats;
    this.emit(StateEvent.BEATS);
  }

  /** The tracker's grid, kept apart from the current one (which the user may have corrected). */
  setTrackedBeats(beats) {
    this.trackedBeats = beats;
  }

  setKeyposeOptions(changes) {
    this.keyposeOptions = { ...this.keyposeOptions, ...changes };
    this.emit(StateEvent.KEYPOSE_OPTIONS);
  }

  /** Marks (or with null forgets) a take's dance cycle; a half-marked cycle ({start} or {end}) waits for the other end. */
  setCycle(takeId, cycle) {
    if (cycle) this.cycles.set(takeId, cycle);
    else this.cycles.delete(takeId);
    this.emit(StateEvent.CYCLES);
  }

  setCompare(takeId) {
    this.compareTakeId = takeId;
    this.emit(StateEvent.COMPARE);
  }

  setTime(seconds) {
    const t = Math.min(Math.max(0, seconds), this.duration);
    if (t === this.time) return;
    this.time = t;
    this.emit(StateEvent.TIME);
  }

  setPlaying(playing) {
    if (this.playing === playing) return;
    this.playing = playing;
    this.emit(StateEvent.PLAYING);
  }

  setSpeed(speed) {
    this.speed = speed;
    this.emit(StateEvent.PLAYING);
  }

  /** `text`: a message {key, values}, shown in the current language (a plain string is shown as it is). */
  report(level, text) {
    this.messages = [...this.messages, { id: this.nextMessageId++, level, text }].slice(-20);
    this.emit(StateEvent.MESSAGES);
  }

  dismiss(id) {
    this.messages = this.messages.filter((m) => m.id !== id);
    this.emit(StateEvent.MESSAGES);
  }

  setKeyposes(takeId, analysis) {
    this.keyposes.set(takeId, analysis);
    this.emit(StateEvent.KEYPOSES);
  }

  clearKeyposes() {
    this.keyposes.clear();
    this.emit(StateEvent.KEYPOSES);
  }

  get selectedKeyposes() {
    return this.keyposes.get(this.selectedTakeId) ?? null;
  }

  setBusy(busy) {
    this.busy = busy;
    this.emit(StateEvent.BUSY);
  }
}
