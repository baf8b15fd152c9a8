// The page's one analysis session: it owns the app state (the takes, the music, the beats, the keyposes and the
// analyses' results, web/src/app-state.js with its named events) and the core worker, and it is the only caller
// of the worker. Views render the state and send intents (this class's methods); loaders hand it the bytes they
// read. The studio, the exhibit, Learn, the study page and its designer each make one session (three.js
// editor/js/Editor.js: one object with the state, its signals and the commands that change it).
// tests/web/one-worker-caller.test.mjs fails when a module outside web/src/session/ posts to the worker.
import { AppState, StateEvent } from '../app-state.js';
import { CoreClient } from '../core/core-client.js';
import { ErrorCode } from '../core/error-codes.js';
import { CoreMessage } from '../core/messages.js';
import { buildLowDimRequest, markedCycle } from './lowdim-request.js';
import { buildStyleRequest } from '../style/style-request.js';
import { message } from '../ui/message-text.js';
import { EigenAnalysis } from './eigen-analysis.js';
import { keepKeyposesCurrent } from './keep-keyposes-current.js';

/**
 * @typedef {import('../core/boundary').CoreCalls} CoreCalls
 * @typedef {import('../core/boundary').BeatGrid} BeatGrid
 * @typedef {import('../core/boundary').Meter} Meter
 */

/** The worker every session starts: the core's wasm module in a module worker (web/src/core/core-worker.js). */
function startCoreWorker() {
  return new Worker(new URL('../core/core-worker.js', import.meta.url), { type: 'module' });
}

export class AnalysisSession {
  /** @type {CoreClient} */
  #core;

  /**
   * @param {{state?: AppState, analyseKeyposes?: boolean, createWorker?: () => Worker}} [options] analyseKeyposes:
   *   keep every take's keyposes current as the takes, beats and thresholds change (the studio; the study
   *   analyses the takes it is given)
   */
  constructor({ state = new AppState(), analyseKeyposes = true, createWorker = startCoreWorker } = {}) {
    this.state = state;
    this.#core = new CoreClient(createWorker);
    // A restarted worker is told where the user looks; the state (takes, beats, settings) stays on the page.
    this.#core.onRestart = (reason, code) => state.report('warning', code === ErrorCode.ABORTED
      ? message('studio:analysisStopped') : message('studio:workerRestarted', {}, reason));
    /** The Eigen motion view's model (kept in the worker), its state and its intents. */
    this.eigen = new EigenAnalysis(this, (type, args, transfer) => this.#call(type, args, transfer));
    /** @type {Promise<{result: import('../core/boundary').LowDimResult, takeIds: number[]}> | null} */
    this.allRebuilt = null;
    for (const e of [StateEvent.TAKES, StateEvent.KEYPOSES, StateEvent.CYCLES]) state.on(e, () => { this.allRebuilt = null; });
    if (analyseKeyposes) keepKeyposesCurrent(state, (args, transfer) => this.#call(CoreMessage.EXTRACT_KEYPOSES, args, transfer));
  }

  /**
   * @template {keyof CoreCalls} T
   * @param {T} type
   * @param {CoreCalls[T]['args']} args
   * @param {Transferable[]} [transfer]
   */
  #call(type, args, transfer = []) {
    return this.#core.call(type, args, { transfer });
  }

  /** Stops the analysis running now (the busy indicator's Stop); a fresh worker takes over. */
  abort() {
    this.#core.abort();
  }

  /**
   * What a crashed worker does (for the tests): pending calls fail with `reason`, a fresh worker takes over.
   * @param {string} reason
   */
  restartWorker(reason) {
    this.#core.restart(reason);
  }

  // ---- Opening: the loaders' bytes, parsed by the core ----

  /** @param {import('../core/boundary').SynthesizeDemoOptions} [options] */
  synthesizeDemo(options = {}) {
    return this.#call(CoreMessage.SYNTHESIZE_DEMO, { options });
  }

  /**
   * Reads a take file (its bytes move to the worker).
   * @param {CoreCalls['readTake']['args']} args
   */
  readTake(args) {
    return this.#call(CoreMessage.READ_TAKE, args, [args.bytes.buffer, ...(args.companion ? [args.companion.bytes.buffer] : [])]);
  }

  /**
   * A take without music gets beats from its own motion, with its energy for the timeline's lane; set on the take.
   * @param {{positions: Float32Array, fps: number, ownBeats?: BeatGrid | null, ownMeter?: Meter, motionCurve?: object}} take
   */
  async beatsFromMotion(take) {
    const positions = take.positions.slice();
    const result = await this.#call(CoreMessage.BEATS_FROM_MOTION, { positions, fps: take.fps }, [positions.buffer]);
    take.ownBeats = { ...result.beats, source: 'motion' };
    take.ownMeter = result.meter;
    take.motionCurve = { values: result.curve.values, rate: result.curve.rate, label: 'studio:timeline.motionEnergy' };
  }

  /**
   * The music's beats, onset strength and meter (the state keeps its samples; a copy moves to the worker).
   * @param {Float32Array} samples mono
   * @param {number} sampleRate
   */
  trackBeats(samples, sampleRate) {
    const copy = samples.slice();
    return this.#call(CoreMessage.TRACK_BEATS, { samples: copy, sampleRate }, [copy.buffer]);
  }

  // ---- Analyses of the state's takes ----

  /**
   * Bar and count of every beat with a meter.
   * @param {number} beatCount
   * @param {{beatsPerBar: number, downbeatPhase: number}} meter
   */
  countBeats(beatCount, { beatsPerBar, downbeatPhase }) {
    return this.#call(CoreMessage.COUNT_BEATS, { beatCount, beatsPerBar, downbeatPhase });
  }

  /**
   * Keyposes of a take that is not (yet) in the state: a study stimulus, a designer's take.
   * @param {{positions: Float32Array, fps: number}} take its positions are copied
   * @param {Float64Array} beatTimes
   */
  keyposesOf(take, beatTimes) {
    const positions = take.positions.slice();
    const beats = Float64Array.from(beatTimes);
    return this.#call(CoreMessage.EXTRACT_KEYPOSES, { positions, fps: take.fps, beatTimes: beats }, [positions.buffer, beats.buffer]);
  }

  /**
   * Precision and recall of a take's keyposes against its known ones, for the state's thresholds with the given
   * values varied (the method's figures 2.27–2.30).
   * @param {{positions: Float32Array, fps: number, referenceKeyposes: {times: ArrayLike<number>}}} take
   * @param {{primes?: number[], heights?: number[], heightsAtBasePrime?: number[]}} varied
   */
  sweepThresholds(take, varied) {
    const { state } = this;
    const positions = take.positions.slice();
    const beatTimes = Float64Array.from(state.beats?.times ?? []);
    const referenceTimes = Float64Array.from(take.referenceKeyposes.times);
    return this.#call(CoreMessage.SWEEP_THRESHOLDS,
      { positions, fps: take.fps, beatTimes, referenceTimes, options: { ...state.keyposeOptions, ...varied } },
      [positions.buffer, beatTimes.buffer, referenceTimes.buffer]);
  }

  /**
   * Which of the state's takes the style experiment would use, and which have too few keyposes (their names).
   * @param {Parameters<typeof buildStyleRequest>[1]} asked
   */
  styleTakes(asked) {
    const { args, skipped } = buildStyleRequest(this.state, asked);
    return { count: args.takes.length, skipped };
  }

  /**
   * The style experiment on the state's takes with their keyposes (see style/style-request.js for `asked`).
   * @param {Parameters<typeof buildStyleRequest>[1]} asked
   */
  async recognizeStyle(asked) {
    const { args, transfer, takeIds, skipped } = buildStyleRequest(this.state, asked);
    if (args.takes.length === 0) return { result: null, takeIds, skipped };
    return { result: await this.#call(CoreMessage.STYLE_RECOGNIZE, args, transfer), takeIds, skipped };
  }

  /**
   * Every take of the state with keyposes rebuilt (the exhibit's mini study): computed once for each set of
   * takes, keyposes and cycles, then reused. A take that does not repeat gets the core's excerpt.
   * @param {number} approach 1 or 2
   */
  rebuildAll(approach) {
    this.allRebuilt ??= (async () => {
      const { args, transfer, takeIds } = buildLowDimRequest(this.state, approach);
      if (!args.takes.length) throw new Error('the keyposes are not found yet');
      return { result: await this.#call(CoreMessage.LOW_DIM, args, transfer), takeIds };
    })().catch((error) => {
      this.allRebuilt = null;  // the next ask computes again
      throw error;
    });
    return this.allRebuilt;
  }

  /**
   * Given takes rebuilt (a study's stimuli, in the designer and in each participant's browser alike).
   * @param {import('../core/boundary').LowDimArgs} args
   */
  rebuildTakes(args) {
    return this.#call(CoreMessage.LOW_DIM, args);
  }

  /**
   * A TRC file of body positions (the core writes it).
   * @param {Float32Array} positions copied
   * @param {number} fps
   */
  async writeTrc(positions, fps) {
    const copy = positions.slice();
    return (await this.#call(CoreMessage.WRITE_TRC, { positions: copy, fps }, [copy.buffer])).text;
  }

  // ---- Intents that change the state ----

  /**
   * Marks one end of the selected take's dance cycle at the playhead (half a mark waits for the other end).
   * @param {'start' | 'end'} end
   */
  markCycle(end) {
    const { state } = this;
    const take = state.selectedTake;
    if (!take) return;
    const frame = Math.min(take.frameCount - 1, Math.max(0, Math.round(state.time * take.fps)));
    const cycle = { ...state.cycles.get(take.id), [end]: frame };
    state.setCycle(take.id, cycle);
    if (cycle.start !== undefined && cycle.end !== undefined && !markedCycle(cycle)) {
      state.report('warning', message('lowdim:cycle.backwards', { take: take.name, start: cycle.start, end: cycle.end }));
    }
  }

  /** Forgets the selected take's marked cycle: the core's rule decides again (its cycle, else its excerpt). */
  forgetCycle() {
    if (this.state.selectedTake) this.state.setCycle(this.state.selectedTake.id, null);
  }
}
