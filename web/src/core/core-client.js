// The page's side of the core worker: id-matched promises, transfer lists, and a clean restart when the worker
// dies (its pending calls are rejected with a message that says what happened). Messages and their results are
// declared in boundary.d.ts.
import { CoreError, ErrorCode } from './error-codes.js';

/**
 * @typedef {import('./boundary').CoreCalls} CoreCalls
 * @typedef {{resolve: (result: any) => void, reject: (error: Error) => void}} PendingCall
 */

export class CoreClient {
  /** @param {() => Worker} createWorker */
  constructor(createWorker) {
    this.createWorker = createWorker;
    /** @type {Map<number, PendingCall>} */
    this.pending = new Map();
    this.nextId = 1;
    /** @type {Worker} */
    this.worker = createWorker();
    /** @type {((reason: string, code: string) => void) | null} told when the worker had to be restarted (why, and the error code) */
    this.onRestart = null;
    this.listen();
  }

  /** A fresh worker in place of the one before (whose calls were settled). */
  start() {
    this.worker = this.createWorker();
    this.listen();
  }

  listen() {
    this.worker.onmessage = (event) => this.receive(event.data);
    this.worker.onerror = (event) => {
      event.preventDefault?.();
      this.restart(`the analysis worker stopped: ${event.message || 'unknown error'}`);
    };
  }

  /** @param {import('./boundary').CoreReply} message */
  receive(message) {
    const call = this.pending.get(message.id);
    if (!call) return;
    this.pending.delete(message.id);
    if ('error' in message) call.reject(new CoreError(message.error.code, message.error.message, message.error.labels, message.error.guess));
    else call.resolve(message.result);
  }

  /**
   * Runs one core stage in the worker.
   * @template {keyof CoreCalls} T
   * @param {T} type a CoreMessage
   * @param {CoreCalls[T]['args']} args plain data; typed arrays in `transfer` are moved, not copied
   * @param {{transfer?: Transferable[]}} [options]
   * @returns {Promise<{ok: true} & CoreCalls[T]['result']>}
   */
  call(type, args, { transfer = [] } = {}) {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      /** @type {import('./boundary').CoreRequest<T>} */
      const request = { id, type, args };
      this.worker.postMessage(request, transfer);
    });
  }

  /**
   * Stops whatever the worker is doing; pending calls fail with `reason`, and a fresh worker takes over.
   * @param {string} reason
   * @param {string} [code]
   */
  restart(reason, code = ErrorCode.WORKER_CRASHED) {
    this.worker.terminate();
    const calls = [...this.pending.values()];
    this.pending.clear();
    for (const call of calls) call.reject(new CoreError(code, reason));
    this.start();
    this.onRestart?.(reason, code);
  }

  abort() {
    this.restart('the analysis was stopped', ErrorCode.ABORTED);
  }
}
