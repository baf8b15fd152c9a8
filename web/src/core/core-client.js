// The page's side of the core worker: id-matched promises, transfer lists, and a clean restart when the worker
// dies (its pending calls are rejected with a message that says what happened).
import { CoreError, ErrorCode } from './error-codes.js';

export class CoreClient {
  /** @param {() => Worker} createWorker */
  constructor(createWorker) {
    this.createWorker = createWorker;
    this.pending = new Map();  // id → {resolve, reject, onProgress}
    this.nextId = 1;
    this.onRestart = null;     // (reason) => void, told when the worker had to be restarted
    this.start();
  }

  start() {
    this.worker = this.createWorker();
    this.worker.onmessage = (event) => this.receive(event.data);
    this.worker.onerror = (event) => {
      event.preventDefault?.();
      this.restart(`the analysis worker stopped: ${event.message || 'unknown error'}`);
    };
  }

  receive(message) {
    const call = this.pending.get(message.id);
    if (!call) return;
    if (message.progress) {
      call.onProgress?.(message.progress);
      return;
    }
    this.pending.delete(message.id);
    if (message.ok) call.resolve(message.result);
    else call.reject(new CoreError(message.error.code, message.error.message));
  }

  /**
   * Runs one core stage in the worker.
   * @param {string} type a CoreMessage
   * @param {object} args plain data; typed arrays in `transfer` are moved, not copied
   * @param {{transfer?: Transferable[], onProgress?: (p: {label: string}) => void}} [options]
   */
  call(type, args, { transfer = [], onProgress } = {}) {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject, onProgress });
      this.worker.postMessage({ id, type, args }, transfer);
    });
  }

  /** Stops whatever the worker is doing; pending calls fail with `reason`, and a fresh worker takes over. */
  restart(reason, code = ErrorCode.WORKER_CRASHED) {
    this.worker.terminate();
    const calls = [...this.pending.values()];
    this.pending.clear();
    for (const call of calls) call.reject(new CoreError(code, reason));
    this.start();
    this.onRestart?.(reason);
  }

  abort() {
    this.restart('the analysis was stopped', ErrorCode.ABORTED);
  }
}
