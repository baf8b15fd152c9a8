// The comparison sheet lines up two performers, each by its own beats: by bar and count, or by time; a row is
// never empty, and a side whose beats are not counted is lined up by time.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { alignKeyposes, pairingTolerance, SheetAlignment } from '../../web/src/export/align-keyposes.js';

// A side at 10 fps: keyposes at the given frames, each on beat = frame / 5; counted in bars of `perBar` when given.
const side = (frames, perBar = 4, firstBeat = 0) => ({
  keyposes: frames.map((frame) => ({ frame, beat: frame / 5 })),
  fps: 10,
  countOf: perBar ? (beat) => ({ bar: Math.floor((beat - firstBeat) / perBar) + 1, count: ((beat - firstBeat) % perBar) + 1 }) : () => null,
});

test('by count, keyposes on the same bar and count of their own grids share a row, whatever their times', () => {
  // Take B's bar 1 starts 4 beats later than A's: its keypose at frame 20 (beat 4) is bar 1 · 1, like A's frame 0.
  const { rows, align } = alignKeyposes([side([0, 10, 25]), side([20, 30], 4, 4)], SheetAlignment.COUNT);
  assert.equal(align, 'count');
  assert.deepEqual(rows.map((r) => [r.bar, r.count, r.cells.map((c) => c?.k.frame ?? null)]), [
    [1, 1, [0, 20]], [1, 3, [10, 30]], [2, 2, [25, null]],
  ]);
  assert.ok(rows.every((r) => r.cells.some(Boolean)), 'no empty row');
});

test('by time, neighbours within half the smaller median gap pair up and the rest stand alone', () => {
  const a = side([0, 20, 40, 60]);
  const b = side([2, 41, 80]);
  const { rows, align } = alignKeyposes([a, b], SheetAlignment.TIME);
  assert.equal(align, 'time');
  assert.deepEqual(rows.map((r) => r.cells.map((c) => c?.k.frame ?? null)), [[0, 2], [20, null], [40, 41], [60, null], [null, 80]]);
  assert.equal(pairingTolerance([{ time: 0 }, { time: 2 }, { time: 4 }], [{ time: 0 }, { time: 3 }]), 1);
});

test('a side without counts is lined up by time even when counts were asked for', () => {
  const { align, rows } = alignKeyposes([side([0, 20]), side([0, 20], 0)], SheetAlignment.COUNT);
  assert.equal(align, 'time');
  assert.equal(rows.length, 2);
});
