// The beat corrections the timeline and tap-along make, on small grids with known answers.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { addBeat, applyTaps, moveBeat, nearestBeat, removeBeat, tempoOf } from '../../web/src/beats/beat-grid-edits.js';

const grid = (times) => ({ times: Float64Array.from(times), confidence: new Float64Array(times.length).fill(0.5), tempoBpm: tempoOf(times), source: 'music' });
const even = grid([0.5, 1, 1.5, 2, 2.5, 3]);

test('tempo is 60 over the median interval, so one wrong beat does not move it', () => {
  assert.equal(tempoOf(Float64Array.from([0, 0.5, 1, 1.5, 1.7, 2.5])), 120);
  assert.equal(tempoOf(Float64Array.from([1])), 0);
});

test('the nearest beat within the tolerance, or -1', () => {
  assert.equal(nearestBeat(even, 1.04, 0.05), 1);
  assert.equal(nearestBeat(even, 1.24, 0.05), -1);
});

test('a moved beat stays between its neighbours, and the grid says it was edited', () => {
  const moved = moveBeat(even, 2, 1.62);
  assert.deepEqual(Array.from(moved.times), [0.5, 1, 1.62, 2, 2.5, 3]);
  assert.equal(moved.source, 'edited');
  assert.equal(moved.confidence[2], 1);
  assert.equal(moved.confidence[1], 0.5);
  const clamped = moveBeat(even, 2, 5);
  assert.ok(clamped.times[2] < 2 && clamped.times[2] > 1.9);
  assert.equal(even.times[2], 1.5, 'the original grid is not changed');
});

test('added beats go in order; removed beats go', () => {
  assert.deepEqual(Array.from(addBeat(even, 1.25).times), [0.5, 1, 1.25, 1.5, 2, 2.5, 3]);
  assert.deepEqual(Array.from(removeBeat(even, 0).times), [1, 1.5, 2, 2.5, 3]);
});

test('taps replace the beats of the span they cover, and fewer than four change nothing', () => {
  assert.equal(applyTaps(even, [1, 1.4, 1.8]), null);
  const tapped = applyTaps(even, [1.1, 1.5, 1.9, 2.3]);
  // The tap interval is 0.4 s: every beat in [1.1 − 0.2, 2.3 + 0.2] goes (1, 1.5, 2 and 2.5), the taps come in.
  assert.deepEqual(Array.from(tapped.times).map((t) => Number(t.toFixed(3))), [0.5, 1.1, 1.5, 1.9, 2.3, 3]);
  assert.equal(tapped.source, 'tapped');
  assert.ok(Math.abs(tapped.tempoBpm - 150) < 1e-9);
});
