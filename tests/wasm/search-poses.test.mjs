// The archive's pose search through the wasm core (searchPoses, core/archive/search_poses.h): the same
// ranking as a plain JavaScript brute force over the same descriptors, for Float32Array and for the archive's
// Int16Array blob values, the body halves, and clear errors for arguments of the wrong kind.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadCore } from './load-core.mjs';

const DIM = 96;

/** Deterministic pseudo-random descriptors (body heights, within ±0.9), count × 96. */
function descriptors(count, seed) {
  let s = seed >>> 0;
  const out = new Float32Array(count * DIM);
  for (let i = 0; i < out.length; i++) {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    out[i] = (s / 2 ** 32 - 0.5) * 1.8;
  }
  return out;
}

/** The k nearest by a JavaScript loop: [{index, distance}] in increasing distance (ties: lower index). */
function bruteForce(data, count, query, k, weights = null) {
  const all = [];
  for (let i = 0; i < count; i++) {
    let sum = 0;
    for (let d = 0; d < DIM; d++) {
      const diff = data[i * DIM + d] - query[d];
      sum += (weights ? weights[d] : 1) * diff * diff;
    }
    all.push({ index: i, distance: Math.sqrt(sum) });
  }
  all.sort((a, b) => a.distance - b.distance || a.index - b.index);
  return all.slice(0, k);
}

test('searchPoses ranks Float32Array descriptors as a JavaScript brute force does, the query itself first', async () => {
  const core = await loadCore();
  const data = descriptors(3000, 7);
  const query = data.slice(41 * DIM, 42 * DIM);
  const r = core.searchPoses(data, 3000, query, { k: 8 });
  assert.equal(r.ok, true, r.error?.message);
  const expected = bruteForce(data, 3000, query, 8);
  assert.deepEqual(r.results.map((m) => m.index), expected.map((m) => m.index));
  assert.equal(r.results[0].index, 41);
  assert.equal(r.results[0].distance, 0);
  r.results.forEach((m, i) => assert.ok(Math.abs(m.distance - expected[i].distance) < 1e-5));
});

test('searchPoses on Int16Array blob values gives distances in body heights, as the floats they encode', async () => {
  const core = await loadCore();
  const floats = descriptors(2000, 11);
  const blobs = Int16Array.from(floats, (v) => Math.round(v * 8192));
  const decoded = Float32Array.from(blobs, (v) => v / 8192);
  const query = blobs.slice(5 * DIM, 6 * DIM);
  const r = core.searchPoses(blobs, 2000, query, { k: 5 });
  assert.equal(r.ok, true, r.error?.message);
  const expected = bruteForce(decoded, 2000, decoded.slice(5 * DIM, 6 * DIM), 5);
  assert.deepEqual(r.results.map((m) => m.index), expected.map((m) => m.index));
  r.results.forEach((m, i) => assert.ok(Math.abs(m.distance - expected[i].distance) < 1e-5));
});

test('searchPoses searches a new array anew and the same array again with the same answer', async () => {
  const core = await loadCore();
  const a = descriptors(500, 3);
  const b = descriptors(500, 4);
  const query = b.slice(9 * DIM, 10 * DIM);
  const first = core.searchPoses(a, 500, query, { k: 3 });
  const again = core.searchPoses(a, 500, query, { k: 3 });
  assert.deepEqual(again.results, first.results);
  const other = core.searchPoses(b, 500, query, { k: 3 });
  assert.equal(other.results[0].index, 9);
  assert.equal(other.results[0].distance, 0);
  assert.notEqual(first.results[0].distance, 0);
});

test('searchPoses with body upper or lower compares only that half, and the two halves rank differently', async () => {
  const core = await loadCore();
  const data = descriptors(1000, 5);
  const query = descriptors(1, 99);
  const upper = core.searchPoses(data, 1000, query, { k: 10, body: 'upper' });
  const lower = core.searchPoses(data, 1000, query, { k: 10, body: 'lower' });
  const whole = core.searchPoses(data, 1000, query, { k: 10 });
  assert.equal(upper.ok && lower.ok && whole.ok, true);
  assert.notDeepEqual(upper.results.map((m) => m.index), lower.results.map((m) => m.index));
  // Each half's distance is at most the whole body's for the same candidate.
  for (const m of whole.results) {
    const one = data.slice(m.index * DIM, (m.index + 1) * DIM);
    const u = core.searchPoses(one, 1, query, { k: 1, body: 'upper' }).results[0].distance;
    assert.ok(u <= m.distance + 1e-6);
  }
});

test('searchPoses with the relational descriptor finds a pose itself first', async () => {
  const core = await loadCore();
  const data = descriptors(400, 8);
  const r = core.searchPoses(data, 400, data.slice(17 * DIM, 18 * DIM), { k: 3, descriptor: 'relational' });
  assert.equal(r.ok, true, r.error?.message);
  assert.equal(r.results[0].index, 17);
  assert.ok(r.results[0].distance < 1e-6);
});

test('searchPoses refuses descriptors, counts, queries and options of the wrong kind, saying which', async () => {
  const core = await loadCore();
  const data = descriptors(10, 1);
  const query = data.slice(0, DIM);
  const bad = [
    [core.searchPoses([1, 2], 1, query, {}), /descriptors must be a Float32Array or an Int16Array/],
    [core.searchPoses(data, 11, query, {}), /fewer than count × 96/],
    [core.searchPoses(data, 1.5, query, {}), /count must be a whole number/],
    [core.searchPoses(data, 10, new Int16Array(DIM), {}), /query must be one descriptor/],
    [core.searchPoses(data, 10, query, { body: 'left' }), /body must be whole, upper or lower/],
    [core.searchPoses(data, 10, query, { descriptor: 'angles' }), /not one of positions, relational/],
    [core.searchPoses(data, 10, query, { k: 0 }), /k/],
  ];
  for (const [r, message] of bad) {
    assert.equal(r.ok, false);
    assert.equal(r.error.code, 'invalid_argument');
    assert.match(r.error.message, message);
  }
});
