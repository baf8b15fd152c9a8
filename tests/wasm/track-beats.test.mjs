import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadCore } from './load-core.mjs';

function clicks(bpm, seconds, rate, offset = 0.25) {
  const x = new Float32Array(Math.round(seconds * rate));
  for (let t = offset; t < seconds; t += 60 / bpm) {
    const i0 = Math.round(t * rate);
    for (let k = 0; k < 200 && i0 + k < x.length; k++) x[i0 + k] = Math.sin(k * 0.6) * Math.exp(-k / 40);
  }
  return x;
}

test('trackBeats finds the tempo and phase of a click track, with its onset curve', async () => {
  const core = await loadCore();
  const r = core.trackBeats(clicks(120, 20, 22050), 22050, {});
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.ok(Math.abs(r.beats.tempoBpm - 120) < 1, `tempo ${r.beats.tempoBpm}`);
  assert.equal(r.beats.source, 'music');
  assert.equal(r.beats.times.length, r.beats.confidence.length);
  // Beats on the clicks (0.25 s + k·0.5 s) within 30 ms.
  for (const t of r.beats.times.filter((x) => x > 1 && x < 19)) {
    const k = Math.round((t - 0.25) / 0.5);
    assert.ok(Math.abs(t - (0.25 + 0.5 * k)) < 0.03, `beat at ${t}`);
  }
  assert.ok(r.onset.values.length > 100);
  assert.ok(r.onset.rate > 50);
});

test('trackBeats errors arrive as {ok:false, error:{code, message}}', async () => {
  const core = await loadCore();
  assert.equal(core.trackBeats(new Float32Array(22050 * 5), 22050, {}).error.code, 'not_enough_data');
  assert.equal(core.trackBeats([0, 1], 22050, {}).error.code, 'invalid_argument');
  assert.equal(core.trackBeats(new Float32Array(10), -1, {}).error.code, 'invalid_argument');
  assert.equal(core.trackBeats(new Float32Array(10), 'fast', {}).error.code, 'invalid_argument');
});
