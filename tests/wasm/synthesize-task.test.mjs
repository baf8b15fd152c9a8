// synthesizeTask on the built-in demo's first cycle (4 performers × 8 tasks, truth keyposes): a missing cell is
// synthesised at the predicted length, a recorded one is hidden and measured against both baselines, the
// leave-one-out summary adds up, and bad arguments arrive as errors that name what is wrong.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadCore } from './load-core.mjs';

async function demoCells({ without } = {}) {
  const core = await loadCore();
  const demo = core.synthesizeDemo({ performers: 4, cycles: 1, music: false });
  assert.equal(demo.ok, true, JSON.stringify(demo.error));
  const truth = JSON.parse(demo.truthJson).performers;
  const cells = [];
  demo.performers.forEach((p, i) => {
    const frames = truth[i].keyposes.frames;
    for (let k = 0; k + 1 < frames.length && k < 8; k++) {
      const person = `P${i + 1}`, task = `T${k + 1}`;
      if (without && without.person === person && without.task === task) continue;
      cells.push({ positions: p.positions, fps: p.fps, person, task, startFrame: frames[k], endFrame: frames[k + 1] });
    }
  });
  return { core, cells, truth };
}

test('synthesizeTask fills a cell nobody recorded: frames·99 postures at the predicted length, the corpus counted', async () => {
  const { core, cells } = await demoCells({ without: { person: 'P3', task: 'T5' } });
  const r = core.synthesizeTask({ cells, person: 'P3', task: 'T5' });
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.recorded, false);
  assert.equal(r.hidden, false);
  assert.equal(r.errorMm, null);
  assert.equal(r.recording, null);
  assert.ok(r.frames > 50 && r.frames < 100, `frames ${r.frames}`);
  assert.equal(r.synthesis.constructor, Float32Array);
  assert.equal(r.synthesis.length, r.frames * 99);
  assert.equal(r.taskMean.length, r.frames * 99);
  assert.equal(r.model.filledCells, 1);
  assert.equal(r.model.observed.reduce((s, v) => s + v, 0), 31);
  assert.ok(r.synthesis.every(Number.isFinite));
});

test('synthesizeTask hides a recorded cell and measures it: errors in mm, the recording beside the synthesis', async () => {
  const { core, cells } = await demoCells();
  const r = core.synthesizeTask({ cells, person: 'P2', task: 'T3' });
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.recorded, true);
  assert.equal(r.hidden, true);
  assert.equal(r.recording.length, r.synthesis.length);
  for (const key of ['synthesis', 'taskMean', 'taskMeanPlusOffset'])
    assert.ok(r.errorMm[key] > 1 && r.errorMm[key] < 200, `${key}: ${r.errorMm[key]} mm`);
  assert.equal(r.model.filledCells, 1);  // the hidden one
});

test('synthesizeTask leaveOneOut: one row per cell and a summary that is their mean', async () => {
  const { core, cells } = await demoCells();
  const r = core.synthesizeTask({ cells, leaveOneOut: true });
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.cells.length, 32);
  const mean = r.cells.reduce((s, c) => s + c.synthesisMm, 0) / r.cells.length;
  assert.ok(Math.abs(mean - r.summary.synthesisMm) < 1e-9);
  const beats = r.cells.filter((c) => c.synthesisMm < c.taskMeanMm && c.synthesisMm < c.taskMeanPlusOffsetMm).length;
  assert.equal(r.summary.synthesisBeatsBoth, beats);
});

test('synthesizeTask refuses bad arguments with what and where', async () => {
  const { core, cells } = await demoCells();
  const refused = (args, pattern) => {
    const r = core.synthesizeTask(args);
    assert.equal(r.ok, false);
    assert.equal(r.error.code, 'invalid_argument');
    assert.match(r.error.message, pattern);
  };
  refused({ cells: [], person: 'P1', task: 'T1' }, /args\.cells must be a non-empty array/);
  refused({ cells }, /args\.person and args\.task name the cell/);
  refused({ cells, person: 'P9', task: 'T1' }, /no cell of person 'P9'/);
  refused({ cells, person: 'P1', task: 'T1', ridge: 0 }, /ridge/);
  refused({ cells: [{ ...cells[0], person: 7 }], person: 'P1', task: 'T1' }, /cells\[0\].*person must be a string/);
  refused({ cells: [cells[0], cells[0]], person: 'P1', task: 'T1' }, /two cells of task 'T1' by 'P1'/);
});
