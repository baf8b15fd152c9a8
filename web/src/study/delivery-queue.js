// Sends the stored answers to the study's collection target and keeps sending until it has acknowledged each
// one: every answer is in IndexedDB first (response-store.js), then a batch of the unacknowledged rows goes out;
// only a 2xx (or the target's own "done") marks them delivered. A failure or a request that does not end in
// time is retried with growing waits. Rows carry their row_id, so a batch sent twice is kept once.
import { t } from '../i18n/i18n.js';

/** @typedef {import('./study-types').TrialRow} TrialRow */

export const DEFAULT_BACKOFF_MS = Object.freeze([1000, 2000, 4000, 8000, 15000]);

/**
 * The row as it leaves the browser: the store's internal keys out, its row_id in.
 * @param {import('./study-types').TrialRow} row
 * @returns {import('./study-types').TrialRow}
 */
export function deliveredRow({ row_key: _key, session_key: _session, delivered_at: _at, ...row }) {
  return row;
}

/**
 * @param {object} p
 * @param {{undelivered: (studyId: string) => Promise<TrialRow[]>, markDelivered: (rows: TrialRow[]) => Promise<void>}} p.store
 * @param {string} p.studyId
 * @param {{send: (rows: TrialRow[], signal: AbortSignal) => Promise<void>}} p.target
 * @param {(status: import('./study-types').DeliveryStatus) => void} [p.onChange]
 * @param {number} [p.requestTimeoutMs] a send that has not ended by then counts as failed (a hung server)
 * @param {readonly number[]} [p.backoffMs] waits before the 1st, 2nd, ... retry (the last one repeats)
 * @param {number} [p.batchSize]
 * @param {{setTimeout: (f: () => void, ms: number) => any, clearTimeout: (id: any) => void}} [p.clock] the timers (a test's fake clock)
 */
export function createDeliveryQueue({ store, studyId, target, onChange = () => {}, requestTimeoutMs = 6000, backoffMs = DEFAULT_BACKOFF_MS, batchSize = 20, clock = globalThis }) {
  let sending = false;
  let dirty = false;
  /** @type {any} */
  let timer = null;  // the clock's timer id (a number in a browser, an object in node)
  let failures = 0;
  /** @type {string|null} */
  let lastError = null;
  /** @type {number|null} */
  let retryAt = null;
  /** @type {TrialRow[]} */
  let pendingRows = [];

  const report = () => onChange({ pendingRows, sending, failures, lastError, retryAt });

  /** @param {TrialRow[]} rows */
  async function sendWithTimeout(rows) {
    const controller = new AbortController();
    let timeout;
    const expired = new Promise((_, reject) => {
      timeout = clock.setTimeout(() => {
        reject(new Error(t('study:delivery.timeout', { seconds: Math.round(requestTimeoutMs / 1000) })));
        controller.abort();  // after the reject, so the race reports the timeout, not the abort it causes
      }, requestTimeoutMs);
    });
    try {
      await Promise.race([target.send(rows.map(deliveredRow), controller.signal), expired]);
    } finally {
      clock.clearTimeout(timeout);
    }
  }

  async function pump() {
    if (sending) {
      dirty = true;
      return;
    }
    sending = true;
    try {
      do {
        dirty = false;
        pendingRows = await store.undelivered(studyId);
        report();
        while (pendingRows.length) {
          const batch = pendingRows.slice(0, batchSize);
          await sendWithTimeout(batch);
          await store.markDelivered(batch);
          failures = 0;
          lastError = null;
          pendingRows = await store.undelivered(studyId);
          report();
        }
      } while (dirty);
    } catch (error) {
      failures += 1;
      lastError = /** @type {{message?: string}|null} */ (error)?.message ?? String(error);
      const wait = backoffMs[Math.min(failures - 1, backoffMs.length - 1)];
      retryAt = Date.now() + wait;
      timer = clock.setTimeout(() => {
        timer = null;
        retryAt = null;
        pump();
      }, wait);
    } finally {
      sending = false;
      report();
    }
  }

  return {
    /** A new answer is stored: send it now, unless a retry is already waiting (its wait is kept). */
    kick() {
      if (timer === null) pump();
    },
    /** Send now, without waiting for the scheduled retry (the participant's "Try again"). */
    retryNow() {
      if (timer !== null) clock.clearTimeout(timer);
      timer = null;
      retryAt = null;
      pump();
    },
    stop() {
      if (timer !== null) clock.clearTimeout(timer);
      timer = null;
    },
  };
}
