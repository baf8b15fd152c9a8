import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadCore } from './load-core.mjs';

test('extractKeyposes finds the demo performers keyposes on their beats', async () => {
  const core = await loadCore();
  const demo = core.synthesizeDemo({ performers: 1, cycles: 2 });
  assert.equal(demo.ok, true);
  const p = demo.performers[0];
  const r = core.extractKeyposes(p.positions, p.fps, demo.beats.times, {});
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.energy.global.length, p.frameCount);
  assert.equal(r.energy.local.length, p.frameCount);
  assert.equal(r.candidates.global.constructor, Int32Array);
  const truth = JSON.parse(demo.truthJson).performers[0];
  const truthFrames = truth.keyposes.frames;
  // Every true keypose has an extracted keypose within 0.1 s.
  for (const f of truthFrames) {
    const nearest = Math.min(...r.keyposes.map((k) => Math.abs(k.frame - f)));
    assert.ok(nearest <= 0.1 * p.fps, `true keypose at frame ${f}: nearest extracted ${nearest} frames away`);
  }
  for (const k of r.keyposes) {
    assert.ok(['global', 'local'].includes(k.source));
    assert.ok(Math.abs(k.time - k.frame / p.fps) < 1e-9);
  }
  // A higher prime and height threshold can only keep or drop candidates, never add.
  const strict = core.extractKeyposes(p.positions, p.fps, demo.beats.times, { globalPrime: 0.01, globalHeight: 1e9 });
  assert.ok(strict.candidates.global.length <= r.candidates.global.length);
});

test('extractKeyposes errors arrive as {ok:false, error:{code, message}}', async () => {
  const core = await loadCore();
  const beats = new Float64Array([0.5, 1, 1.5]);
  assert.equal(core.extractKeyposes([1, 2, 3], 60, beats, {}).error.code, 'invalid_argument');
  assert.equal(core.extractKeyposes(new Float32Array(98), 60, beats, {}).error.code, 'invalid_argument');
  assert.equal(core.extractKeyposes(new Float32Array(99 * 10), 0, beats, {}).error.code, 'invalid_argument');
  assert.equal(core.extractKeyposes(new Float32Array(99 * 10), 60, [0.5], {}).error.code, 'invalid_argument');
});
