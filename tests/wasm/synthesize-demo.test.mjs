import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadCore } from './load-core.mjs';

// Whole-body speed per frame (m/s summed over the markers): positions averaged over ±4 frames and differenced
// over ±2, so that the 1 mm marker noise (about 0.35 m/s summed over 33 markers frame to frame) does not decide
// which frame is stillest.
function bodySpeed(positions, frames, fps) {
  const columns = positions.length / frames;
  const prefix = new Float64Array((frames + 1) * columns);
  for (let t = 0; t < frames; t++)
    for (let c = 0; c < columns; c++) prefix[(t + 1) * columns + c] = prefix[t * columns + c] + positions[t * columns + c];
  const smooth = (t, c) => {
    const lo = Math.max(0, t - 4), hi = Math.min(frames, t + 5);
    return (prefix[hi * columns + c] - prefix[lo * columns + c]) / (hi - lo);
  };
  const speed = new Float64Array(frames);
  for (let t = 2; t < frames - 2; t++) {
    let s = 0;
    for (let m = 0; m < columns; m += 3) {
      let d2 = 0;
      for (let k = 0; k < 3; k++) d2 += (smooth(t + 2, m + k) - smooth(t - 2, m + k)) ** 2;
      s += Math.sqrt(d2) * fps / 4;
    }
    speed[t] = s;
  }
  return speed;
}

// The pose at frame t in the body's own frame (origin the waist centre, x to the right hip, z up): a performer's
// keyposes compared across cycles although they travel round the floor.
function bodyPose(positions, labels, t) {
  const columns = labels.length * 3;
  const at = (name) => {
    const m = labels.indexOf(name);
    return [0, 1, 2].map((k) => positions[t * columns + 3 * m + k]);
  };
  const [lf, rf, lb, rb] = ['LFWT', 'RFWT', 'LBWT', 'RBWT'].map(at);
  const centre = [0, 1, 2].map((k) => (lf[k] + rf[k] + lb[k] + rb[k]) / 4);
  const right = [rf[0] + rb[0] - lf[0] - lb[0], rf[1] + rb[1] - lf[1] - lb[1]];
  const norm = Math.hypot(right[0], right[1]);
  const x = [right[0] / norm, right[1] / norm];
  const y = [-x[1], x[0]];
  const pose = [];
  for (let m = 0; m < labels.length; m++) {
    const d = [0, 1, 2].map((k) => positions[t * columns + 3 * m + k] - centre[k]);
    pose.push(d[0] * x[0] + d[1] * x[1], d[0] * y[0] + d[1] * y[1], d[2]);
  }
  return pose;
}

// The default demo, made once for the tests that read it.
let defaultDemo = null;
async function demoOf() {
  const core = await loadCore();
  defaultDemo ??= core.synthesizeDemo({});
  assert.equal(defaultDemo.ok, true, JSON.stringify(defaultDemo.error));
  return defaultDemo;
}

const distance = (a, b) => Math.sqrt(a.reduce((s, v, i) => s + (v - b[i]) ** 2, 0));

// Sound energy in [from, to) seconds.
function energy(samples, rate, from, to) {
  let s = 0;
  for (let i = Math.max(0, Math.round(from * rate)); i < Math.min(samples.length, Math.round(to * rate)); i++) s += samples[i] ** 2;
  return s;
}

test('synthesizeDemo gives 8 performers and music the length of their dance, each its own body', async () => {
  const demo = await demoOf();
  assert.equal(demo.performers.length, 8);
  const p = demo.performers[0];
  assert.equal(p.fps, 60);
  assert.equal(p.positions.length, p.frameCount * 99);
  assert.ok(p.positions.every(Number.isFinite));
  assert.equal(demo.music.sampleRate, 44100);
  const musicS = demo.music.samples.length / demo.music.sampleRate;
  assert.ok(Math.abs(musicS - p.frameCount / p.fps) < 0.1, `music ${musicS} s vs motion ${p.frameCount / p.fps} s`);
  assert.equal(demo.beats.times.length, 73);
  assert.equal(demo.beats.source, 'synth');
  // Performers differ (their own proportions and timing).
  const q = demo.performers[1];
  let differ = 0;
  for (let i = 0; i < 99; i++) differ = Math.max(differ, Math.abs(p.positions[i] - q.positions[i]));
  assert.ok(differ > 0.01);
});

test("synthesizeDemo's ground truth describes its takes and music: same frames, markers, beats and samples", async () => {
  const demo = await demoOf();
  const truth = JSON.parse(demo.truthJson);
  assert.equal(truth.performers.length, demo.performers.length);
  assert.equal(truth.fps, demo.performers[0].fps);
  assert.equal(truth.frame_count, demo.performers[0].frameCount);
  assert.deepEqual(truth.markers, demo.performers[0].labels);
  assert.equal(truth.music.sample_count, demo.music.samples.length);
  assert.equal(truth.beats.times_s.length, demo.beats.times.length);
  truth.beats.times_s.forEach((t, i) => assert.ok(Math.abs(t - demo.beats.times[i]) < 1e-9, `beat ${i}`));
  for (const [i, performer] of truth.performers.entries()) {
    assert.equal(performer.subject, demo.performers[i].name);
    const { frames, times_s: times, beats } = performer.keyposes;
    assert.equal(frames.length, truth.options.cycles * truth.options.keyposes_per_cycle + 1);
    frames.forEach((f, j) => {
      assert.equal(f, Math.round(times[j] * truth.fps), `performer ${i + 1} keypose ${j}: frame of its time`);
      // On its beat, within the performer's lead/lag and jitter (±30 ms).
      assert.ok(Math.abs(times[j] - truth.beats.times_s[beats[j]]) <= 0.03 + 1e-9, `performer ${i + 1} keypose ${j}`);
    });
  }
});

test("synthesizeDemo's truth keyposes are where each performer is stillest, the same id the same pose", async () => {
  const demo = await demoOf();
  const truth = JSON.parse(demo.truthJson);
  const n = truth.options.keyposes_per_cycle;
  let worstFrames = 0, worstShare = 0;
  for (const [i, p] of demo.performers.entries()) {
    const { frames, ids } = truth.performers[i].keyposes;
    const speed = bodySpeed(p.positions, p.frameCount, p.fps);
    for (let j = 0; j < frames.length; j++) {
      // The stillest frame within a quarter of the way to the neighbouring keyposes is the truth's frame.
      const before = j > 0 ? frames[j] - frames[j - 1] : frames[j + 1] - frames[j];
      const after = j + 1 < frames.length ? frames[j + 1] - frames[j] : before;
      let stillest = frames[j];
      for (let t = frames[j] - Math.floor(before / 4); t <= frames[j] + Math.floor(after / 4); t++)
        if (speed[t] < speed[stillest]) stillest = t;
      worstFrames = Math.max(worstFrames, Math.abs(stillest - frames[j]));
      assert.ok(Math.abs(stillest - frames[j]) <= 3,
        `performer ${i + 1} keypose ${j}: stillest at frame ${stillest}, truth says ${frames[j]}`);
      // And the body is nearly still there: a small share of the fastest speed of the move that follows.
      if (j + 1 < frames.length) {
        let fastest = 0;
        for (let t = frames[j]; t < frames[j + 1]; t++) fastest = Math.max(fastest, speed[t]);
        worstShare = Math.max(worstShare, speed[frames[j]] / fastest);
        assert.ok(speed[frames[j]] < 0.15 * fastest, `performer ${i + 1} keypose ${j}: ${speed[frames[j]]} of ${fastest} m/s`);
      }
    }
    // Ids: keypose j is the choreography's keypose j mod n, and its pose is nearest to the keyposes of the same
    // id in the other cycles.
    const poses = frames.map((f) => bodyPose(p.positions, p.labels, f));
    for (let j = 0; j < frames.length; j++) {
      assert.equal(ids[j], j % n, `performer ${i + 1} keypose ${j}`);
      let nearest = -1, best = Infinity;
      for (let k = 0; k < frames.length; k++) {
        if (Math.floor(k / n) === Math.floor(j / n)) continue;  // another cycle
        const d = distance(poses[j], poses[k]);
        if (d < best) best = d, nearest = k;
      }
      assert.equal(ids[nearest], ids[j], `performer ${i + 1} keypose ${j} (id ${ids[j]}) looks most like id ${ids[nearest]}`);
    }
  }
  console.log(`truth keyposes vs stillest frame: at most ${worstFrames} frames apart; speed there at most ${(100 * worstShare).toFixed(1)} % of the move's fastest`);
});

test("synthesizeDemo's truth beats are where the music strikes: more sound just after each beat than before it, and more than off the beat", async () => {
  const demo = await demoOf();
  const truth = JSON.parse(demo.truthJson);
  const { samples, sampleRate } = demo.music;
  const beats = truth.beats.times_s;
  const window = 0.03;
  let weakest = Infinity;
  for (let i = 0; i < beats.length; i++) {
    const b = beats[i];
    const onset = energy(samples, sampleRate, b, b + window);
    const rise = onset / Math.max(energy(samples, sampleRate, b - window, b), 1e-12);
    weakest = Math.min(weakest, rise);
    assert.ok(rise > 2, `beat ${i} at ${b.toFixed(3)} s: ${rise.toFixed(2)} times the sound before it`);
    // A quarter of the way to the next beat (between the beat and its off-beat eighth) nothing starts.
    if (i + 1 < beats.length) {
      const q = b + (beats[i + 1] - b) / 4;
      assert.ok(onset > energy(samples, sampleRate, q, q + window),
        `beat ${i}: the music is louder a quarter of a beat later than on the beat`);
    }
  }
  console.log(`music: each truth beat has at least ${weakest.toFixed(1)} times the sound of the 30 ms before it`);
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
