import assert from 'node:assert/strict';
import { test } from 'node:test';
import { demoTakes } from './demo-takes.mjs';

const DIMS = [1, 2, 3, 4, 5, 6];

function assertRhoCurve(rho, label) {
  assert.equal(rho.constructor, Float64Array, label);
  assert.ok(rho.length >= DIMS.length, `${label}: ${rho.length} values`);
  for (let k = 1; k < rho.length; k++) assert.ok(rho[k] >= rho[k - 1] - 1e-12, `${label}: ρ falls at K′ = ${k + 1}`);
  assert.ok(rho[0] > 0 && rho[rho.length - 1] <= 1 + 1e-9, `${label}: ρ within (0, 1]`);
  assert.ok(Math.abs(rho[rho.length - 1] - 1) < 1e-6, `${label}: ρ reaches 1 with every component`);
}

test('lowDim rebuilds each take with 1..6 dimensions of both prototypes, in the shapes the app draws', async () => {
  const { core, takes } = await demoTakes();
  const r = core.lowDim({ takes, dims: Int32Array.from(DIMS), approach: 1 });
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.deepEqual(Array.from(r.dims), DIMS);
  assertRhoCurve(r.variance.keypose, 'keypose ρ');
  assertRhoCurve(r.variance.uniform, 'uniform ρ');
  assert.equal(r.takes.length, 3);
  assert.deepEqual(Array.from(r.eigenAxes), ['c1', 'c2', 'c3']);

  const p = r.prototype;
  assert.equal(p.approach, 1);
  assert.equal(p.dim, 99);
  assert.equal(p.mean.length, 99);
  assert.equal(p.components.length, p.componentCount * 99);
  assert.equal(p.eigenvalues.length, p.componentCount);
  for (let c = 1; c < p.componentCount; c++) assert.ok(p.eigenvalues[c] <= p.eigenvalues[c - 1] + 1e-9);
  // Row-major: each run of 99 values is one unit-length component, orthogonal to the next.
  const row = (c) => p.components.subarray(c * 99, (c + 1) * 99);
  const dot = (a, b) => a.reduce((s, v, i) => s + v * b[i], 0);
  assert.ok(Math.abs(dot(row(0), row(0)) - 1) < 1e-4);
  assert.ok(Math.abs(dot(row(0), row(1))) < 1e-4);

  let keyposePoints = 0;
  r.takes.forEach((t, i) => {
    const frames = t.cycle.end - t.cycle.start;
    assert.ok(t.cycle.start >= 0 && frames > 1, `take ${i} cycle ${t.cycle.start}..${t.cycle.end}`);
    assert.equal(t.fps, 60);
    assert.equal(t.original.constructor, Float32Array);
    assert.equal(t.original.length, frames * 99);
    assert.equal(t.keypose.length, DIMS.length);
    assert.equal(t.uniform.length, DIMS.length);
    for (const rebuilt of [...t.keypose, ...t.uniform]) assert.equal(rebuilt.length, frames * 99);
    assert.equal(t.endEffectorError.keypose.constructor, Float64Array);
    assert.equal(t.endEffectorError.keypose.length, DIMS.length);
    assert.equal(t.endEffectorError.uniform.length, DIMS.length);
    // More dimensions rebuild the hands and feet better than one.
    assert.ok(t.endEffectorError.keypose[5] < t.endEffectorError.keypose[0]);
    assert.ok(t.endEffectorError.uniform[5] < t.endEffectorError.uniform[0]);
    // The 6D rebuild is closer to the original than the 1D one (the arrays are what the error measures).
    const distance = (a) => a.reduce((s, v, j) => s + (v - t.original[j]) ** 2, 0);
    assert.ok(distance(t.keypose[5]) < distance(t.keypose[0]));
    assert.equal(t.eigenCurve.length, frames * 3);
    assert.ok(t.keyposeFrames.length >= 2);
    assert.equal(t.uniformFrames.length, t.keyposeFrames.length);
    keyposePoints += t.keyposeFrames.length;
  });

  // An eigen keypose is the eigen curve at its keypose's frame.
  const k = r.eigenKeyposes;
  assert.equal(k.points.length, 3 * keyposePoints);
  assert.equal(k.take.length, keyposePoints);
  for (let i = 0; i < k.take.length; i++) {
    const t = r.takes[k.take[i]];
    const f = t.keyposeFrames[k.order[i]] - t.cycle.start;
    for (let a = 0; a < 3; a++) assert.ok(Math.abs(k.points[3 * i + a] - t.eigenCurve[3 * f + a]) < 1e-4);
  }
  // The same for the uniform poses in the uniform prototype's space.
  const u = r.eigenUniformPoses;
  assert.equal(u.points.length, 3 * keyposePoints);
  for (let i = 0; i < u.take.length; i++) {
    const t = r.takes[u.take[i]];
    const f = t.uniformFrames[u.order[i]] - t.cycle.start;
    for (let a = 0; a < 3; a++) assert.ok(Math.abs(u.points[3 * i + a] - t.eigenCurveUniform[3 * f + a]) < 1e-4);
  }
});

test('lowDim approach 2 and a user-marked cycle', async () => {
  const { core, takes } = await demoTakes(2);
  takes[1].cycle = { start: 30, end: 190 };
  const r = core.lowDim({ takes, dims: Int32Array.from([1, 3]), approach: 2 });
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.prototype.approach, 2);
  assert.deepEqual(Array.from(r.eigenAxes), ['x1', 'y1', 'z1']);
  assertRhoCurve(r.variance.keypose, 'approach 2 keypose ρ');
  assert.deepEqual({ start: r.takes[1].cycle.start, end: r.takes[1].cycle.end }, { start: 30, end: 190 });
  assert.equal(r.takes[1].original.length, 160 * 99);
  assert.equal(r.takes[1].keypose.length, 2);
  assert.ok(r.takes[0].endEffectorError.keypose[1] < r.takes[0].endEffectorError.keypose[0]);
});

test('lowDim asks for no more dimensions than the prototypes have', async () => {
  const { core, takes } = await demoTakes(1);
  const r = core.lowDim({ takes, dims: Int32Array.from([2, 500]), approach: 1 });
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.dims[0], 2);
  assert.equal(r.dims[1], r.maxDims);
  assert.ok(r.maxDims < 500);
});

test('lowDim errors arrive as {ok:false, error:{code, message}} and name the take', async () => {
  const { core, takes } = await demoTakes(2);
  const dims = Int32Array.from(DIMS);
  const codeOf = (args) => core.lowDim(args).error?.code;
  assert.equal(codeOf(undefined), 'invalid_argument');
  assert.equal(codeOf({ dims }), 'invalid_argument');
  assert.equal(codeOf({ takes: [], dims }), 'empty_input');
  assert.equal(codeOf({ takes, dims: new Int32Array(0) }), 'invalid_argument');
  assert.equal(codeOf({ takes, dims: Int32Array.from([0]) }), 'invalid_argument');
  assert.equal(codeOf({ takes, dims, approach: 3 }), 'invalid_argument');

  // Too few keyposes to see a repeat: the core's one rule takes the excerpt (first keypose to the last there is).
  const fewKeyposes = core.lowDim({ takes: [takes[0], { ...takes[1], keyposeFrames: Int32Array.from([10, 70]) }], dims });
  assert.equal(fewKeyposes.ok, true, fewKeyposes.error?.message);
  assert.deepEqual(fewKeyposes.takes[1].cycle, { start: 10, end: 70, period: 0, score: 0, source: 'excerpt' });
  assert.equal(fewKeyposes.takes[0].cycle.source, 'found');
  // No keypose at all: nothing to build a prototype from, refused with the take's name.
  const noKeyposes = core.lowDim({ takes: [takes[0], { ...takes[1], keyposeFrames: new Int32Array(0) }], dims });
  assert.equal(noKeyposes.ok, false);
  assert.equal(noKeyposes.error.code, 'not_enough_data');
  assert.match(noKeyposes.error.message, /performer 2/);

  const badPositions = core.lowDim({ takes: [takes[0], { ...takes[1], positions: new Float32Array(98) }], dims });
  assert.equal(badPositions.error.code, 'invalid_argument');
  assert.match(badPositions.error.message, /takes\[1\]/);
  const unordered = core.lowDim({ takes: [{ ...takes[0], keyposeFrames: Int32Array.from([50, 20, 90]) }], dims });
  assert.match(unordered.error.message, /ascending/);
  const outside = core.lowDim({ takes: [{ ...takes[0], cycle: { start: -5, end: 40 } }], dims });
  assert.equal(outside.error.code, 'invalid_argument');
});

test('writeTrc writes body positions as TRC with the body-model marker names', async () => {
  const { core, takes } = await demoTakes(1);
  const frames = 12;
  const r = core.writeTrc(takes[0].positions.slice(0, frames * 99), 60);
  assert.equal(r.ok, true, JSON.stringify(r.error));
  const lines = r.text.split('\n').filter((l) => l.trim() !== '');
  assert.match(lines[0], /^PathFileType/);
  assert.match(r.text, /LFHD/);
  assert.equal(lines.length, 5 + frames);  // PathFileType, rate names, rate values, marker names, X1 Y1 Z1
  const last = lines.at(-1).split('\t');
  assert.equal(last[0], String(frames));
  assert.equal(last.length, 2 + 99);
  assert.equal(core.writeTrc(new Float32Array(98), 60).error.code, 'invalid_argument');
  assert.equal(core.writeTrc(new Float32Array(99), 0).error.code, 'invalid_argument');
});
