import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadCore } from './load-core.mjs';

test('synthesizeDemo gives 8 performers, music and a ground truth that agree with each other', async () => {
  const core = await loadCore();
  const demo = core.synthesizeDemo({});
  assert.equal(demo.ok, true, JSON.stringify(demo.error));
  assert.equal(demo.performers.length, 8);
  const p = demo.performers[0];
  assert.equal(p.fps, 60);
  assert.equal(p.positions.length, p.frameCount * 99);
  assert.ok(p.positions.every(Number.isFinite));
  assert.equal(demo.music.sampleRate, 44100);
  const musicS = demo.music.samples.length / demo.music.sampleRate;
  assert.ok(Math.abs(musicS - p.frameCount / p.fps) < 0.1, `music ${musicS} s vs motion ${p.frameCount / p.fps} s`);
  const truth = JSON.parse(demo.truthJson);
  assert.equal(truth.performers.length, 8);
  assert.equal(demo.beats.times.length, 73);
  assert.equal(demo.beats.source, 'synth');
  // Performers differ (their own proportions and timing).
  const q = demo.performers[1];
  let differ = 0;
  for (let i = 0; i < 99; i++) differ = Math.max(differ, Math.abs(p.positions[i] - q.positions[i]));
  assert.ok(differ > 0.01);
});

test('synthesizeDemo is deterministic per seed and checks its options', async () => {
  const core = await loadCore();
  const a = core.synthesizeDemo({ performers: 2, cycles: 1, seed: 7 });
  const b = core.synthesizeDemo({ performers: 2, cycles: 1, seed: 7 });
  const c = core.synthesizeDemo({ performers: 2, cycles: 1, seed: 8 });
  assert.deepEqual(a.performers[1].positions, b.performers[1].positions);
  assert.notDeepEqual(a.performers[1].positions, c.performers[1].positions);
  const bad = core.synthesizeDemo({ performers: 0 });
  assert.equal(bad.ok, false);
  assert.equal(bad.error.code, 'invalid_argument');
  const notObject = core.synthesizeDemo(5);
  assert.equal(notObject.error.code, 'invalid_argument');
});
