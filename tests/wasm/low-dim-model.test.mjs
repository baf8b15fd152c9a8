// lowDimModel / lowDimRebuild / lowDimRelease (bind_low_dim_model.cpp): the Eigen motion view's calls keep the
// model in the module and send only the shown take's cycle, with the same numbers lowDim gives for it.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { demoTakes } from './demo-takes.mjs';

const DIMS = Int32Array.of(1, 2, 3, 4, 5, 6);

function maxDifference(a, b) {
  assert.equal(a.length, b.length);
  let most = 0;
  for (let i = 0; i < a.length; i++) most = Math.max(most, Math.abs(a[i] - b[i]));
  return most;
}

// The shown cycle's arrays against lowDim's take: the same within Float32 rounding.
function assertSameCycle(cycle, full, label) {
  assert.ok(maxDifference(cycle.original, full.original) === 0, `${label}: original`);
  for (const row of ['keypose', 'uniform']) {
    assert.equal(cycle[row].length, full[row].length, `${label}: ${row} count`);
    cycle[row].forEach((m, i) => assert.ok(maxDifference(m, full[row][i]) < 1e-5, `${label}: ${row}[${i}]`));
    assert.ok(maxDifference(cycle.endEffectorError[row], full.endEffectorError[row]) < 1e-6, `${label}: ${row} errors`);
  }
  assert.ok(maxDifference(cycle.eigenCurve, full.eigenCurve) === 0, `${label}: eigen curve`);
}

test('lowDimModel sends only the shown take rebuilt, with the numbers lowDim gives for it', async () => {
  const { core, takes } = await demoTakes();
  const full = core.lowDim({ takes, dims: DIMS, approach: 1 });
  const model = core.lowDimModel({ takes, dims: DIMS, approach: 1, show: 1 });
  assert.equal(model.ok, true, JSON.stringify(model.error));
  try {
    assert.ok(Number.isInteger(model.handle) && model.handle > 0);
    assert.deepEqual(Array.from(model.dims), Array.from(full.dims));
    assert.deepEqual(Array.from(model.variance.keypose), Array.from(full.variance.keypose));
    assert.equal(model.eigenKeyposes.order.length, full.eigenKeyposes.order.length);
    assert.equal(model.takes.length, 3);
    model.takes.forEach((t, i) => {
      assert.deepEqual(t.cycle, full.takes[i].cycle);
      assert.deepEqual(Array.from(t.keyposeFrames), Array.from(full.takes[i].keyposeFrames));
      assert.equal(t.original, undefined, `take ${i} carries no frames`);
    });
    assert.equal(model.shown.take, 1);
    assertSameCycle(model.shown, full.takes[1], 'shown take 1');
  } finally {
    core.lowDimRelease(model.handle);
  }
});

test('lowDimRebuild rebuilds another take, or other dimensions, from the kept model as lowDim would', async () => {
  const { core, takes } = await demoTakes();
  const full = core.lowDim({ takes, dims: DIMS, approach: 2 });
  const model = core.lowDimModel({ takes, dims: DIMS, approach: 2 });
  assert.equal(model.ok, true, JSON.stringify(model.error));
  try {
    assert.equal(model.shown.take, 0);
    const other = core.lowDimRebuild({ handle: model.handle, take: 2 });
    assert.equal(other.ok, true, JSON.stringify(other.error));
    assert.equal(other.take, 2);
    assertSameCycle(other, full.takes[2], 'take 2');
    const four = core.lowDimRebuild({ handle: model.handle, take: 2, dims: Int32Array.of(4) });
    assert.deepEqual(Array.from(four.dims), [4]);
    assert.equal(four.keypose.length, 1);
    assert.ok(maxDifference(four.keypose[0], full.takes[2].keypose[3]) < 1e-5);
    assert.ok(Math.abs(four.endEffectorError.uniform[0] - full.takes[2].endEffectorError.uniform[3]) < 1e-6);
  } finally {
    core.lowDimRelease(model.handle);
  }
});

test('a released or pushed-out model is refused by lowDimRebuild, saying to compute it again', async () => {
  const { core, takes } = await demoTakes(2);
  const first = core.lowDimModel({ takes, dims: DIMS, approach: 1 });
  assert.equal(first.ok, true, JSON.stringify(first.error));
  core.lowDimRelease(first.handle);
  const released = core.lowDimRebuild({ handle: first.handle, take: 0 });
  assert.equal(released.ok, false);
  assert.equal(released.error.code, 'invalid_argument');
  assert.match(released.error.message, new RegExp(`lowDimRebuild: model ${first.handle} is not kept .*compute it again`));

  // At most four are kept: a fifth pushes out the oldest.
  const handles = [];
  for (let i = 0; i < 5; i++) handles.push(core.lowDimModel({ takes, dims: DIMS, approach: 1 }).handle);
  assert.equal(core.lowDimRebuild({ handle: handles[0], take: 0 }).ok, false);
  assert.equal(core.lowDimRebuild({ handle: handles[4], take: 1 }).ok, true);
  handles.forEach((h) => core.lowDimRelease(h));
});

test('lowDimModel and lowDimRebuild refuse a take index outside the takes, naming it', async () => {
  const { core, takes } = await demoTakes(2);
  const bad = core.lowDimModel({ takes, dims: DIMS, approach: 1, show: 2 });
  assert.equal(bad.ok, false);
  assert.match(bad.error.message, /lowDimModel: option show must be between 0 and 1, got 2/);
  const model = core.lowDimModel({ takes, dims: DIMS, approach: 1 });
  const outside = core.lowDimRebuild({ handle: model.handle, take: 5 });
  assert.equal(outside.ok, false);
  assert.match(outside.error.message, /lowDimRebuild: take 5 is outside the model's 2 takes/);
  core.lowDimRelease(model.handle);
});
