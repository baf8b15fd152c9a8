// Memory at scale: a 30-minute, 120 fps, 41-marker take must load (or be refused with too_large before the
// heap runs out), and the wasm heap's high-water mark is measured against the decoded input
// (#frames × #markers × 3 × 4 bytes), on a fresh module per call (thirty-minute-take.mjs).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { FPS, FRAMES, MB, MINUTES, freshCore, mb, thirtyMinuteC3d } from './thirty-minute-take.mjs';

// The heap's high-water mark over the decoded input, measured on this machine plus about 10 % (the heap grows
// in steps of up to 96 MB). readTake's peak is the take in floats next to the larger of the file's bytes
// (freed once parsed; the take moves into their place) and the mapped body motion in doubles (filled and
// smoothed in place), about 307 MB, plus the heap's last growth step;
// extractKeyposes holds the Float32 input, its doubles and the energy stages' arrays. The target is 3x.
const READ_RATIO_BOUND = 3.8;  // measured 3.43 (348 MB; 5.08 with the take in doubles); the target is 3x
const KEYPOSE_RATIO_BOUND = 2.2;  // measured 1.99 (202 MB)

test('a 30-minute 120 fps 41-marker C3D loads with its keyposes, within a measured heap budget', async (t) => {
  const { file, decodedBytes } = await thirtyMinuteC3d();
  t.diagnostic(`C3D ${mb(file.length)}, decoded input ${mb(decodedBytes)} (${FRAMES} frames x 41 markers)`);

  const reader = await freshCore();
  const startHeap = reader.HEAP8.buffer.byteLength;
  const read = reader.readTake(file, 'long.c3d', undefined, {});
  const readHeap = reader.HEAP8.buffer.byteLength;
  if (!read.ok) {
    // A refusal is allowed, but only as too_large, before the heap ran out, saying how big the take is.
    assert.equal(read.error.code, 'too_large', read.error.message);
    assert.match(read.error.message, /216000 frames × 41 markers needs about \d+ MB/);
    t.diagnostic(`refused: ${read.error.message}`);
    return;
  }
  assert.equal(read.take.frameCount, FRAMES);
  assert.equal(read.take.fps, FPS);
  assert.equal(read.take.sourceMarkerCount, 41);
  assert.equal(read.take.positions.length, FRAMES * 99);

  const analyser = await freshCore();
  const beatTimes = Float64Array.from({ length: MINUTES * 60 * 2 - 1 }, (_, i) => 0.5 * (i + 1));
  const keyposes = analyser.extractKeyposes(read.take.positions, FPS, beatTimes, {});
  const keyposeHeap = analyser.HEAP8.buffer.byteLength;
  assert.equal(keyposes.ok, true, JSON.stringify(keyposes.error));
  assert.equal(keyposes.energy.global.length, FRAMES);
  // The dancer holds a keypose every second beat of ~100 BPM: hundreds over 30 minutes, all inside the take.
  assert.ok(keyposes.keyposes.length > 500, `${keyposes.keyposes.length} keyposes`);
  assert.ok(keyposes.keyposes.every((k) => k.frame >= 0 && k.frame < FRAMES));

  const readRatio = readHeap / decodedBytes;
  const keyposeRatio = keyposeHeap / decodedBytes;
  t.diagnostic(`heap: start ${mb(startHeap)}, readTake peak ${mb(readHeap)} = ${readRatio.toFixed(2)}x decoded, ` +
    `extractKeyposes peak ${mb(keyposeHeap)} = ${keyposeRatio.toFixed(2)}x decoded (target 3x)`);
  // Measured ratios with a margin for the heap's growth steps: they fail when a change adds a copy.
  assert.ok(readRatio < READ_RATIO_BOUND, `readTake heap ${readRatio.toFixed(2)}x the decoded input`);
  assert.ok(keyposeRatio < KEYPOSE_RATIO_BOUND, `extractKeyposes heap ${keyposeRatio.toFixed(2)}x the decoded input`);
});

test('a motion file too big to read within the heap budget is refused as too_large before it is copied', async () => {
  const core = await freshCore();
  const before = core.HEAP8.buffer.byteLength;
  const huge = new Uint8Array(600 * MB);  // zeros: the refusal must come from the size alone
  huge.set([2, 0x50]);
  const r = core.readTake(huge, 'huge.c3d', undefined, {});
  assert.equal(r.ok, false);
  assert.equal(r.error.code, 'too_large', r.error.message);
  assert.match(r.error.message, /a file of 600 MB/);
  assert.ok(core.HEAP8.buffer.byteLength - before < 16 * MB, 'the file was copied into the heap');
});
