import assert from 'node:assert/strict';
import { test } from 'node:test';

const { createDeliveryQueue, deliveredRow } = await import('../../web/src/study/delivery-queue.js');

// An in-memory response store with the two calls the queue uses.
function memoryStore(rows) {
  const stored = rows.map((r) => ({ ...r, row_key: r.row_id, session_key: 's' }));
  return {
    stored,
    add(row) { stored.push({ ...row, row_key: row.row_id, session_key: 's' }); },
    async undelivered() { return stored.filter((r) => !r.delivered_at); },
    async markDelivered(batch) { for (const b of batch) stored.find((r) => r.row_key === b.row_key).delivered_at = 'now'; },
  };
}

// A server that keeps one row per row_id and fails the way the plan says: 'ok', 500 or 'hang' per request.
function flakyServer(plan) {
  const kept = new Map();
  let requests = 0;
  return {
    kept, get requests() { return requests; },
    send(rows, signal) {
      const mode = plan[requests++] ?? 'ok';
      if (mode === 500) return Promise.reject(new Error('the study\'s server answered 500'));
      if (mode === 'hang') return new Promise((_, reject) => signal.addEventListener('abort', () => reject(new Error('aborted'))));
      for (const r of rows) kept.set(r.row_id, (kept.get(r.row_id) ?? 0) + 1);
      return Promise.resolve();
    },
  };
}

const rows = (n, from = 0) => Array.from({ length: n }, (_, i) => ({ row_id: `s/t${from + i}`, answer: i }));
const until = async (condition, ms = 3000) => {
  const end = Date.now() + ms;
  while (!condition()) {
    if (Date.now() > end) throw new Error('timed out');
    await new Promise((r) => setTimeout(r, 5));
  }
};

test('rows reach a server that fails with 500 and then hangs, each row_id kept once, none marked delivered before it was acknowledged', async () => {
  const store = memoryStore(rows(5));
  const server = flakyServer([500, 'hang', 500]);
  const statuses = [];
  const queue = createDeliveryQueue({ store, studyId: 'x', target: server, requestTimeoutMs: 40, backoffMs: [5, 10], batchSize: 2, onChange: (s) => statuses.push(s) });
  queue.kick();
  await until(() => store.stored.every((r) => r.delivered_at));
  assert.deepEqual([...server.kept.values()], [1, 1, 1, 1, 1]);
  assert.equal(server.kept.size, 5);
  assert.equal(server.requests, 3 + 3);  // three failures, then three batches of at most 2
  assert.ok(statuses.some((s) => /did not answer within/.test(s.lastError ?? '')), 'the hang was reported as a timeout');
  assert.ok(statuses.some((s) => /500/.test(s.lastError ?? '')));
  assert.equal(statuses.at(-1).lastError, null);
  assert.equal(statuses.at(-1).pendingRows.length, 0);
});

test('a row stored while a batch is in flight is sent after it, and a kick during a backoff wait does not cut the wait short', async () => {
  const store = memoryStore(rows(1));
  let release;
  const sent = [];
  let calls = 0;
  // The wait is measured between the failed request and the retry themselves (a poll's own delay under load
  // would otherwise count against it).
  let failedAt = 0;
  let retriedAt = 0;
  const target = {
    send(batch) {
      calls += 1;
      sent.push(...batch.map((r) => r.row_id));
      if (calls === 1) return new Promise((resolve) => { release = resolve; });
      if (calls === 2) {
        failedAt = Date.now();
        return Promise.reject(new Error('down'));
      }
      retriedAt = Date.now();
      return Promise.resolve();
    },
  };
  const queue = createDeliveryQueue({ store, studyId: 'x', target, requestTimeoutMs: 1000, backoffMs: [80] });
  queue.kick();
  await until(() => release);
  store.add({ row_id: 's/t9' });
  queue.kick();  // while the first batch is in flight
  release();
  await until(() => calls === 2);
  queue.kick();  // during the 80 ms wait
  await new Promise((r) => setTimeout(r, 20));
  assert.equal(calls, 2, 'no request before the wait is over');
  await until(() => store.stored.every((r) => r.delivered_at));
  assert.ok(retriedAt - failedAt >= 75, `retried ${retriedAt - failedAt} ms after the failure`);
  assert.deepEqual(sent, ['s/t0', 's/t9', 's/t9']);
});

test('a delivered row leaves the store\'s keys behind and keeps its row_id', () => {
  assert.deepEqual(deliveredRow({ row_key: 'k', session_key: 's', delivered_at: 'x', row_id: 'k', rt: 3 }), { row_id: 'k', rt: 3 });
});
