import assert from 'node:assert/strict';
import { test } from 'node:test';
import { loadCore } from './load-core.mjs';

// The built-in demo (8 performers, 4 cycles of 8 keyposes) as recognizeStyle takes.
let demoPromise = null;
function demo() {
  demoPromise ??= loadCore().then((core) => {
    const d = core.synthesizeDemo({ music: false });
    assert.equal(d.ok, true, JSON.stringify(d.error));
    const truth = JSON.parse(d.truthJson);
    return { core, performers: d.performers, truth, beats: d.beats };
  });
  return demoPromise;
}

async function truthTakes() {
  const { core, performers, truth } = await demo();
  const takes = performers.map((p, i) => ({
    positions: p.positions, fps: p.fps, person: p.name, keyposeFrames: Int32Array.from(truth.performers[i].keyposes.frames),
  }));
  return { core, takes, truth };
}

const sum = (a) => a.reduce((s, v) => s + v, 0);
const diagonal = (counts, n) => sum(Array.from({ length: n }, (_, k) => counts[k * n + k]));

function assertConsistent(r, mode, name) {
  const n = mode.confusion.labels.length;
  assert.equal(mode.confusion.counts.constructor, Int32Array, name);
  assert.equal(mode.confusion.counts.length, n * n, name);
  assert.equal(sum(mode.confusion.counts), mode.probes, `${name}: every probe counted once`);
  assert.equal(diagonal(mode.confusion.counts, n), mode.correct, `${name}: the diagonal is the correct probes`);
  assert.equal(mode.accuracy, mode.correct / mode.probes, name);
  const probes = mode.results.filter((x) => r.segments[x.segment].role === 'probe' && x.truth !== null);
  assert.equal(probes.length, mode.probes, `${name}: the probes are the probe-role segments with a truth`);
  assert.equal(probes.filter((x) => x.correct).length, mode.correct, `${name}: the core's verdicts add up`);
  assert.ok(mode.results.every((x) => (x.truth === null) === (x.correct === null)), `${name}: a verdict needs a truth`);
}

test('recognizeStyle on the demo (truth keyposes): cycle 1 trains, cycles 2-4 are recognised (Table 4.1)', async () => {
  const { core, takes, truth } = await truthTakes();
  const r = core.recognizeStyle({ takes, trainCycle: 0 });
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.model.people.length, 8);
  assert.deepEqual(Array.from(r.model.tasks), ['T1', 'T2', 'T3', 'T4', 'T5', 'T6', 'T7', 'T8']);
  assert.deepEqual(Array.from(r.model.ranks), [64, 8, 8]);
  assert.equal(r.segments.length, 8 * 32);
  assert.equal(r.segments.filter((s) => s.role === 'train').length, 64);
  // The segments follow the truth's: same frames, same task within the cycle, same cycle.
  const truthSegments = truth.performers.flatMap((p) => p.segments);
  r.segments.forEach((s, i) => {
    const t = truthSegments[i];
    assert.deepEqual([s.startFrame, s.endFrame, s.task, s.cycle], [t.start_frame, t.end_frame, `T${t.task + 1}`, t.cycle]);
    assert.equal(s.role, s.cycle === 0 ? 'train' : 'probe');
  });
  for (const [name, mode] of [['task', r.task], ['person', r.person]]) {
    assert.equal(mode.results.length, r.segments.length, name);
    assert.equal(mode.probes, 192, name);
    assertConsistent(r, mode, name);
    const first = mode.results[40];
    assert.equal(first.segment, 40);
    assert.equal(first.scores.constructor, Float64Array);
    assert.equal(first.scores.length, mode.labels.length);
    assert.ok(Math.abs(sum(first.scores) - 1) < 1e-9, `${name}: vote shares add up to 1`);
    assert.equal(first.newCategory, false);
  }
  // The core's own test measured 192/192 tasks and 171/192 people on these segments.
  assert.ok(r.task.accuracy >= 0.97, `task accuracy ${r.task.accuracy}`);
  assert.ok(r.person.accuracy >= 0.84, `person accuracy ${r.person.accuracy}`);
  assert.ok(r.person.accuracy > r.person.nearestNeighbourAccuracy, 'the tensor beats the nearest neighbour on people');
  assert.equal(r.task.results[40].truth, r.segments[40].task);
  assert.equal(r.person.results[40].truth, takes[r.segments[40].take].person);
  assert.ok(r.recognitionMs > 0 && r.recognitionMs < 1000, `${r.recognitionMs} ms per segment`);
});

test('recognizeStyle on keyposes extracted from the motion, the cycle found by itself', async () => {
  const { core, performers, truth, beats } = await demo();
  const takes = performers.map((p, i) => {
    const k = core.extractKeyposes(p.positions, p.fps, beats.times, {});
    assert.equal(k.ok, true, JSON.stringify(k.error));
    // The take trimmed to the dance (the ready pose before and after belongs to no cycle), as the app does.
    const dance = truth.performers[i].keyposes.frames;
    const frames = [...new Set(k.keyposes.map((x) => x.frame))]
      .filter((f) => f >= dance[0] - 6 && f <= dance[dance.length - 1] + 6).sort((a, b) => a - b);
    return { positions: p.positions, fps: p.fps, person: p.name, keyposeFrames: Int32Array.from(frames) };
  });
  const r = core.recognizeStyle({ takes });
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.model.tasks.length, 8, 'the cycle found is the dance\'s');
  assert.equal(r.task.probes, 192);
  assertConsistent(r, r.task, 'task');
  assert.ok(r.task.accuracy >= 0.97, `task accuracy ${r.task.accuracy}`);
  assert.ok(r.person.accuracy >= 0.84, `person accuracy ${r.person.accuracy}`);
});

test('recognizeStyle with a performer left out and alien recognition declares them new', async () => {
  const { core, takes } = await truthTakes();
  const left = takes[2].person;
  const r = core.recognizeStyle({ takes, alien: true, epsilon: 0.05, leaveOut: { person: left } });
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.model.people.length, 7);
  assert.ok(!r.model.people.includes(left));
  assert.equal(r.segments.filter((s) => s.role === 'validation').length, 7 * 8, 'cycle 2 of the known people');
  assert.equal(r.person.trained.length, 7);
  assert.deepEqual(Array.from(r.person.confusion.labels).slice(-1), ['new']);
  assertConsistent(r, r.person, 'person');
  const leftResults = r.person.results.filter((x) => r.segments[x.segment].person === left && r.segments[x.segment].role === 'probe');
  assert.equal(leftResults.length, 32);
  const declaredNew = leftResults.filter((x) => x.newCategory && x.predicted === null).length;
  assert.ok(leftResults.every((x) => x.truthInModel === false && x.correct === x.newCategory), 'new is right for an unseen person');
  // The core's Table 4.2 test measured 75 % of new people detected at ε = 0.05.
  assert.ok(declaredNew / leftResults.length >= 0.6, `${declaredNew} of ${leftResults.length} declared new`);
  const n = r.person.confusion.labels.length;
  assert.equal(r.person.confusion.counts[n * n - 1], declaredNew, 'the new row × new column cell');
});

test('recognizeStyle takes a threshold per mode: a wider task band admits more known tasks', async () => {
  const { core, takes } = await truthTakes();
  const leaveOut = { person: takes[2].person };
  const narrow = core.recognizeStyle({ takes, alien: true, leaveOut, epsilon: 0.05 });
  const wide = core.recognizeStyle({ takes, alien: true, leaveOut, epsilon: { task: 0.12, person: 0.05 } });
  assert.equal(narrow.ok && wide.ok, true);
  // The person mode is the same; the task mode declares fewer known tasks new with the wider band.
  assert.equal(wide.person.correct, narrow.person.correct);
  const declaredNew = (r) => r.task.results.filter((x) => r.segments[x.segment].role === 'probe' && x.newCategory).length;
  assert.ok(declaredNew(wide) < declaredNew(narrow), `${declaredNew(wide)} < ${declaredNew(narrow)}`);
  assert.ok(wide.task.correct >= narrow.task.correct);
  assert.deepEqual(wide.epsilon, { task: 0.12, person: 0.05 }, 'the shares used are reported');
  // A member left out keeps the core's default share.
  const defaults = core.recognizeStyle({ takes, alien: true, leaveOut });
  const taskOnly = core.recognizeStyle({ takes, alien: true, leaveOut, epsilon: { task: 0.2 } });
  assert.equal(taskOnly.epsilon.task, 0.2);
  assert.equal(taskOnly.epsilon.person, defaults.epsilon.person);
  assert.equal(taskOnly.person.correct, defaults.person.correct);
});

test('recognizeStyle probes a take without a person label but does not score it', async () => {
  const { core, takes } = await truthTakes();
  const probe = { ...takes[0], person: undefined };
  const r = core.recognizeStyle({ takes: [...takes.slice(1), probe] });
  assert.equal(r.ok, true, JSON.stringify(r.error));
  assert.equal(r.model.people.length, 7);
  const probeResults = r.task.results.filter((x) => r.segments[x.segment].take === 7);
  assert.equal(probeResults.length, 32);
  assert.ok(probeResults.every((x) => x.truth === null));
  assert.equal(r.task.probes, 7 * 24, 'only labelled probes count');
  // The unlabelled take's tasks are still recognised (the same choreography).
  const right = probeResults.filter((x) => x.predicted === r.segments[x.segment].task).length;
  assert.ok(right >= 30, `${right} of 32`);
});

test('recognizeStyle answers bad input with an error object that names what is wrong', async () => {
  const { core, takes } = await truthTakes();
  const bad = (args) => {
    const r = core.recognizeStyle(args);
    assert.equal(r.ok, false);
    return r.error;
  };
  assert.equal(bad(undefined).code, 'invalid_argument');
  assert.match(bad({ takes: [] }).message, /args\.takes/);
  assert.match(bad({ takes: [{ ...takes[0], positions: [1, 2, 3] }] }).message, /takes\[0\].*positions must be a Float32Array/);
  const reversed = Int32Array.from(takes[1].keyposeFrames).reverse();
  const e = bad({ takes: [takes[0], { ...takes[1], keyposeFrames: reversed }] });
  assert.equal(e.code, 'invalid_argument');
  assert.match(e.message, /takes\[1\] \('Performer 2'\).*not increasing/);
  assert.match(bad({ takes: [{ ...takes[0], keyposeFrames: 'x' }] }).message, /keyposeFrames must be an Int32Array/);
  assert.match(bad({ takes: [{ ...takes[0], keyposeFrames: [0, 10.5, 20] }] }).message, /takes\[0\].*whole frame numbers/);
  assert.match(bad({ takes: [{ ...takes[0], person: 3 }] }).message, /takes\[0\]\.person must be a string/);
  assert.match(bad({ takes, epsilon: 2 }).message, /epsilon/);
  assert.match(bad({ takes, epsilon: { task: 0.12, person: -1 } }).message, /epsilon/);
  assert.match(bad({ takes, trainCycle: -1 }).message, /train cycle/);
  assert.match(bad({ takes, ranks: [1, 2] }).message, /ranks/);
  assert.equal(bad({ takes, trainCycle: 9 }).code, 'not_enough_data');
  // Alien recognition needs a second cycle: the takes cut to their first cycle have none.
  const oneCycle = takes.map((t) => ({ ...t, keyposeFrames: t.keyposeFrames.slice(0, 9) }));
  const alien = bad({ takes: oneCycle, alien: true, period: 8 });
  assert.equal(alien.code, 'not_enough_data');
  assert.match(alien.message, /second cycle/);
});
