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
  // The curve's time origin is its lead (OnsetStrengthOptions::lead_s, 10 ms): value i stands for start + i / rate,
  // the beats' time base, so each beat sits on its curve peak there (10 ms late if the start were left out).
  assert.equal(r.onset.start, 0.01);
  const offsets = [];
  for (const t of r.beats.times.filter((x) => x > 1 && x < 19)) {
    const near = Math.round((t - r.onset.start) * r.onset.rate);
    let peak = near;
    for (let i = near - 3; i <= near + 3; i++) if (r.onset.values[i] > r.onset.values[peak]) peak = i;
    offsets.push(t - (r.onset.start + peak / r.onset.rate));
  }
  const meanOffset = offsets.reduce((a, b) => a + b, 0) / offsets.length;
  assert.ok(Math.abs(meanOffset) < 0.004, `beats ${(1e3 * meanOffset).toFixed(1)} ms from the curve's peaks`);
});

test('trackBeats errors arrive as {ok:false, error:{code, message}}', async () => {
  const core = await loadCore();
  assert.equal(core.trackBeats(new Float32Array(22050 * 5), 22050, {}).error.code, 'not_enough_data');
  assert.equal(core.trackBeats([0, 1], 22050, {}).error.code, 'invalid_argument');
  assert.equal(core.trackBeats(new Float32Array(10), -1, {}).error.code, 'invalid_argument');
  assert.equal(core.trackBeats(new Float32Array(10), 'fast', {}).error.code, 'invalid_argument');
});
