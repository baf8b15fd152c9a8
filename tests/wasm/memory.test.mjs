// Memory at scale: a 30-minute, 120 fps, 41-marker take must load (or be refused with too_large before the
// heap runs out), and the wasm heap's high-water mark is measured against the decoded input
// (#frames × #markers × 3 × 4 bytes), on a fresh module per call (thirty-minute-take.mjs).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { FPS, FRAMES, MB, MINUTES, freshCore, mb, thirtyMinuteC3d } from './thirty-minute-take.mjs';

// The heap's high-water mark over the decoded input. readTake's peak is the file's bytes (135 MB) and the take
// in floats (110 MB with validity), held together while the file is parsed (250 MB, 2.47x, with a 1 % heap
// growth step); the file's bytes are then freed and the mapped body motion, floats too (88 MB with validity,
// filled and smoothed in place), is made in their place; the heap's last growth step (emscripten grows it by a
// fifth) makes 290 MB, 2.86x. Issue 17's target is at most 3x. extractKeyposes holds the Float32 input as the body motion's floats,
// the body frames in doubles and the energy stages' arrays: measured 1.23x (125 MB), pinned with a margin for
// the heap's growth steps, so that the pin fails when a change adds a copy of the take.
const READ_RATIO_TARGET = 3;  // issue 17; measured 2.86 (290 MB; 3.43 with the body motion in doubles, 5.08 with the take too)
const KEYPOSE_RATIO_PIN = 1.4;  // measured 1.23 (125 MB; 1.99 with the body motion in doubles)

test('a 30-minute 120 fps 41-marker C3D is read within 3x its decoded size in wasm heap, and its keyposes extracted within a pinned 1.4x', async (t) => {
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
  t.diagnostic(`heap: start ${mb(startHeap)}, readTake peak ${mb(readHeap)} = ${readRatio.toFixed(2)}x decoded ` +
    `(target ${READ_RATIO_TARGET}x), extractKeyposes peak ${mb(keyposeHeap)} = ${keyposeRatio.toFixed(2)}x decoded ` +
    `(pin ${KEYPOSE_RATIO_PIN}x)`);
  assert.ok(readRatio <= READ_RATIO_TARGET,
    `readTake heap ${readRatio.toFixed(2)}x the decoded input, above the ${READ_RATIO_TARGET}x target`);
  assert.ok(keyposeRatio < KEYPOSE_RATIO_PIN,
    `extractKeyposes heap ${keyposeRatio.toFixed(2)}x the decoded input, above its ${KEYPOSE_RATIO_PIN}x pin`);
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
