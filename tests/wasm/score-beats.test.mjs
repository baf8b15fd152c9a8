import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadCore } from './load-core.mjs';

const core = loadCore;  // honours $KEYPOSE_WASM_DIR (the browser benchmark points it at its build)

/** Beats every `period` s from `start` to `end`. */
function grid(start, end, period) {
  const out = [];
  for (let t = start; t < end; t += period) out.push(t);
  return Float64Array.from(out);
}

test('scoreBeats gives 1 for the annotations themselves and ignores the first 5 s', async () => {
  const k = await core();
  const reference = grid(0.5, 30, 0.5);
  const s = k.scoreBeats(reference, reference);
  assert.equal(s.ok, true, JSON.stringify(s.error));
  assert.equal(s.fMeasure, 1);
  assert.equal(s.cmlt, 1);
  assert.equal(s.amlt, 1);
  assert.equal(s.referenceCount, reference.filter((t) => t >= 5).length);
  // Beats only before 5 s count for nothing.
  const early = k.scoreBeats(reference, grid(0.5, 4.9, 0.5));
  assert.equal(early.fMeasure, 0);
  assert.equal(early.estimatedCount, 0);
});

test('scoreBeats: off-beat and double tempo are wrong for F and CMLt but allowed by AMLt', async () => {
  const k = await core();
  const reference = grid(0.5, 30, 0.5);
  const offbeat = k.scoreBeats(reference, grid(0.75, 30, 0.5));
  assert.equal(offbeat.fMeasure, 0);
  assert.equal(offbeat.cmlt, 0);
  assert.ok(offbeat.amlt > 0.95, `off-beat AMLt ${offbeat.amlt}`);
  const double = k.scoreBeats(reference, grid(0.5, 30, 0.25));
  // Every annotation is hit, but half of the estimates are extra: precision ½, recall 1, F ⅔.
  assert.ok(Math.abs(double.fMeasure - 2 / 3) < 0.02, `double-tempo F ${double.fMeasure}`);
  assert.ok(Math.abs(double.precision - 0.5) < 0.02);
  assert.equal(double.recall, 1);
  assert.ok(double.amlt > 0.95, `double-tempo AMLt ${double.amlt}`);
  // 40 ms late is a hit (±70 ms); 100 ms late is not.
  assert.equal(k.scoreBeats(reference, reference.map((t) => t + 0.04)).fMeasure, 1);
  assert.equal(k.scoreBeats(reference, reference.map((t) => t + 0.1)).fMeasure, 0);
});

test('scoreBeats errors name the argument and the entry', async () => {
  const k = await core();
  const ok = grid(0.5, 10, 0.5);
  const notTyped = k.scoreBeats([1, 2, 3], ok);
  assert.equal(notTyped.ok, false);
  assert.equal(notTyped.error.code, 'invalid_argument');
  assert.match(notTyped.error.message, /referenceTimes/);
  const decreasing = k.scoreBeats(ok, Float64Array.from([1, 2, 1.5]));
  assert.equal(decreasing.error.code, 'invalid_argument');
  assert.match(decreasing.error.message, /estimatedTimes.*\[2\]/);
  const nan = k.scoreBeats(Float64Array.from([1, NaN]), ok);
  assert.match(nan.error.message, /referenceTimes\[1\] is not a finite number/);
  // Empty lists are not an error: they score 0.
  assert.equal(k.scoreBeats(ok, new Float64Array(0)).fMeasure, 0);
});

test('scoreTempo: within 4 %, metrical multiples only for acc2', async () => {
  const k = await core();
  assert.deepEqual(k.scoreTempo(122, 120), { ok: true, acc1: true, acc2: true });
  assert.deepEqual(k.scoreTempo(240, 120), { ok: true, acc1: false, acc2: true });
  assert.deepEqual(k.scoreTempo(40, 120), { ok: true, acc1: false, acc2: true });
  assert.deepEqual(k.scoreTempo(130, 120), { ok: true, acc1: false, acc2: false });
  assert.equal(k.scoreTempo('fast', 120).error.code, 'invalid_argument');
  assert.equal(k.scoreTempo(120, 0).error.code, 'invalid_argument');
});
