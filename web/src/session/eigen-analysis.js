// The Eigen motion view's analysis, a part of the session: the core's lowDimModel on the state's takes, kept in
// the worker under a handle while it is current (only the selected performer's cycle is rebuilt and sent;
// choosing another performer asks the kept model for its rebuild, and a new model releases the one before).
// Computed when the view wants it and again when the takes, their keyposes or their marked cycles change. Its
// state (status, result, shown) is announced with StateEvent.EIGEN; the view renders it.
// Each take's cycle is the core's one rule: the cycle the user marked, else the one find_cycle finds, else (the
// dance does not repeat) its keypose excerpt; result.takes[i].cycle.source says which.
import { StateEvent } from '../app-state.js';
import { CoreMessage } from '../core/messages.js';
import { buildLowDimRequest } from './lowdim-request.js';
import { errorMessage } from '../ui/error-message.js';
import { message } from '../ui/message-text.js';

// Keypose analyses arrive one take at a time: wait this long after the last one before computing.
const SETTLE_MS = 300;

/**
 * @typedef {import('../core/boundary').CoreCalls} CoreCalls
 * @typedef {<T extends keyof CoreCalls>(type: T, args: CoreCalls[T]['args'], transfer?: Transferable[]) =>
 *   Promise<CoreCalls[T]['result']>} CoreCall
 * @typedef {'empty' | 'computing' | 'ready' | 'error'} EigenStatus
 */

export class EigenAnalysis {
  /** @type {CoreCall} */
  #call;

  /**
   * @param {{state: import('../app-state.js').AppState}} session
   * @param {CoreCall} call the session's way to the worker
   */
  constructor(session, call) {
    this.state = session.state;
    this.#call = call;
    /** @type {EigenStatus} */
    this.status = 'empty';
    /** @type {import('../ui/message-text.js').Message} the status line */
    this.statusMessage = message('lowdim:status.noTakes');
    /** @type {import('../core/boundary').LowDimModelResult | null} the model kept in the worker under result.handle */
    this.result = null;
    /** @type {number[]} state take id of result.takes[i] */
    this.takeIds = [];
    /** @type {import('../core/boundary').LowDimRebuildResult | null} the selected performer's rebuilt cycle */
    this.shown = null;
    this.approach = 1;
    this.wanted = false;  // the view is on screen
    this.dirty = true;    // the takes changed since the model was made
    this.generation = 0;
    this.rebuildAsked = -1;  // the take index of the rebuild on its way
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this.settleTimer = undefined;
    const state = this.state;
    for (const event of [StateEvent.TAKES, StateEvent.KEYPOSES, StateEvent.CYCLES]) state.on(event, () => this.invalidate());
    state.on(StateEvent.SELECTION, () => { if (this.wanted && this.result) this.rebuildSelected(); });
  }

  /** @param {EigenStatus} status @param {import('../ui/message-text.js').Message} statusMessage */
  #announce(status, statusMessage) {
    this.status = status;
    this.statusMessage = statusMessage;
    this.state.emit(StateEvent.EIGEN);
  }

  /** The view is shown (computed then, if anything changed) or hidden (nothing is computed for it). */
  want(/** @type {boolean} */ visible) {
    this.wanted = visible;
    if (visible && this.dirty) this.compute();
    else if (visible && this.result) this.rebuildSelected();
  }

  /** @param {number} approach 1 (joint) or 2 (per axis) */
  setApproach(approach) {
    this.approach = approach;
    this.dirty = true;
    if (this.wanted) this.compute();
  }

  invalidate() {
    this.dirty = true;
    if (!this.wanted) return;
    clearTimeout(this.settleTimer);
    this.settleTimer = setTimeout(() => this.compute(), SETTLE_MS);
  }

  /** The shown performer's summary (cycle, fps, keyposes) in the result, or null. */
  shownTake() {
    return this.shown && this.result ? this.result.takes[this.shown.take] ?? null : null;
  }

  /** The state id of the shown performer, or null. */
  shownTakeId() {
    return this.shown ? this.takeIds[this.shown.take] ?? null : null;
  }

  // The worker keeps one model: the one before is forgotten.
  #forgetModel() {
    if (this.result) this.#call(CoreMessage.LOW_DIM_RELEASE, { handle: this.result.handle }).catch(() => {});
    this.result = null;
    this.shown = null;
    this.rebuildAsked = -1;
  }

  async compute() {
    clearTimeout(this.settleTimer);
    if (!this.wanted) return;  // hidden since it was scheduled: computed when shown again (still dirty)
    this.dirty = false;
    const mine = ++this.generation;
    const { state } = this;
    const { args, transfer, takeIds } = buildLowDimRequest(state, this.approach);
    if (args.takes.length === 0) {
      this.#forgetModel();
      this.#announce('empty', message(state.takes.length ? 'lowdim:status.waiting' : 'lowdim:status.noTakes'));
      return;
    }
    this.#announce('computing', message('lowdim:status.computing', { count: args.takes.length }));
    try {
      const show = Math.max(0, takeIds.indexOf(state.selectedTakeId ?? -1));
      const r = await this.#call(CoreMessage.LOW_DIM_MODEL, { ...args, show }, transfer);
      if (mine !== this.generation) {
        this.#call(CoreMessage.LOW_DIM_RELEASE, { handle: r.handle }).catch(() => {});
        return;
      }
      this.#forgetModel();
      this.result = r;
      this.shown = r.shown;
      this.takeIds = takeIds;
      this.#announce('ready', message('lowdim:status.computing', { count: args.takes.length }));
    } catch (error) {
      if (mine !== this.generation) return;
      this.#forgetModel();
      this.#announce('error', message('lowdim:status.failed', { error: errorMessage(error) }));
    }
  }

  // The selected performer's rebuild from the kept model, unless it is the one on screen or on its way.
  async rebuildSelected() {
    const { result } = this;
    if (!result) return;
    const index = Math.max(0, this.takeIds.indexOf(this.state.selectedTakeId ?? -1));
    if (index === this.shown?.take || index === this.rebuildAsked) return;
    const mine = this.generation;
    this.rebuildAsked = index;
    try {
      const r = await this.#call(CoreMessage.LOW_DIM_REBUILD, { handle: result.handle, take: index });
      if (mine !== this.generation || this.rebuildAsked !== index) return;
      this.rebuildAsked = -1;
      this.shown = r;
      this.state.emit(StateEvent.EIGEN);
    } catch {
      // The kept model is gone (a restarted worker has none): compute it again, showing this performer.
      if (mine !== this.generation) return;
      this.rebuildAsked = -1;
      this.dirty = true;
      this.compute();
    }
  }
}
