import assert from 'node:assert/strict';
import { test } from 'node:test';
import './support/aliases.mjs';

const { parseStudyConfig } = await import('../../web/src/study/study-config.js');
const { planTrials, participantSeed, candidateSequences } = await import('../../web/src/study/plan-trials.js');

const study = (fields) => {
  const r = parseStudyConfig({ schemaVersion: 1, id: 'test', ...fields });
  assert.ok(r.ok, JSON.stringify(r.errors));
  return r.config;
};

test('the same seed and participant give the same plan; another participant or seed another order', () => {
  const config = study({ seed: 7, repetitions: 2, dimensions: [2, 3] });
  const a = planTrials(config, { performerCount: 4, participantId: 'p1' });
  const b = planTrials(config, { performerCount: 4, participantId: 'p1' });
  assert.deepEqual(a, b);
  const orders = new Set();
  for (const id of ['p1', 'p2', 'p3', 'p4', 'p5']) orders.add(planTrials(config, { performerCount: 4, participantId: id }).trials.map((t) => t.trial_id).join());
  assert.ok(orders.size >= 4, `only ${orders.size} distinct orders for 5 participants`);
  const other = planTrials(study({ seed: 8, repetitions: 2, dimensions: [2, 3] }), { performerCount: 4, participantId: 'p1' });
  assert.notDeepEqual(other.trials.map((t) => t.trial_id), a.trials.map((t) => t.trial_id));
  assert.equal(participantSeed(7, 'p1'), a.seed);
});

test('every sequence is judged `repetitions` times with sides split evenly', () => {
  const config = study({ repetitions: 4, dimensions: [1, 3], practice: false, attentionCheck: false });
  const { trials } = planTrials(config, { performerCount: 3, participantId: 'x' });
  assert.equal(trials.length, 3 * 2 * 4);
  const bySequence = new Map();
  for (const t of trials) bySequence.set(t.sequence_id, [...(bySequence.get(t.sequence_id) ?? []), t]);
  assert.equal(bySequence.size, 6);
  for (const [id, list] of bySequence) {
    assert.equal(list.filter((t) => t.keypose_side === 'left').length, 2, id);
    assert.deepEqual(list.map((t) => t.repetition).sort(), [1, 2, 3, 4]);
    for (const t of list) {
      assert.equal(t.keypose_side === 'left' ? t.left_method : t.right_method, 'keypose');
      assert.equal(t.keypose_side === 'left' ? t.right_method : t.left_method, 'uniform');
    }
  }
});

test('with one repetition, sides balance within a participant and each sequence over the two conditions', () => {
  const config = study({ dimensions: [3], practice: false, attentionCheck: false });
  const seen = { A: null, B: null };
  for (let i = 0; i < 200 && (!seen.A || !seen.B); i++) {
    const plan = planTrials(config, { performerCount: 5, participantId: `p${i}` });
    const left = plan.trials.filter((t) => t.keypose_side === 'left').length;
    assert.ok(Math.abs(left - (plan.trials.length - left)) <= 1, `participant p${i}: ${left} of ${plan.trials.length} left`);
    seen[plan.condition] ??= plan;
  }
  assert.ok(seen.A && seen.B, 'both conditions occur');
  for (const t of seen.A.trials) {
    const u = seen.B.trials.find((x) => x.sequence_id === t.sequence_id);
    assert.notEqual(t.keypose_side, u.keypose_side, `sequence ${t.sequence_id} has the same side in both conditions`);
  }
});

test('conditions are drawn about evenly over participants', () => {
  const config = study({});
  let a = 0;
  for (let i = 0; i < 400; i++) if (planTrials(config, { performerCount: 3, participantId: `id-${i}` }).condition === 'A') a++;
  assert.ok(a > 160 && a < 240, `${a} of 400 in condition A`);
});

test('a practice trial comes first and one attention check later, never first', () => {
  const config = study({ repetitions: 2 });
  for (const id of ['a', 'b', 'c', 'd', 'e', 'f']) {
    const { trials } = planTrials(config, { performerCount: 3, participantId: id });
    assert.equal(trials[0].kind, 'practice');
    const checks = trials.filter((t) => t.kind === 'attention');
    assert.equal(checks.length, 1);
    assert.ok(trials.indexOf(checks[0]) >= 2);
    assert.deepEqual([checks[0].left_method, checks[0].right_method].sort(), ['frozen', 'original']);
    assert.equal(trials.filter((t) => t.kind === 'test').length, 3 * 2);
    assert.deepEqual(trials.map((t) => t.trial_number), trials.map((_, i) => i + 1));
    assert.equal(new Set(trials.map((t) => t.trial_id)).size, trials.length);
  }
});

test('`sequences` draws that many of the performer × dimension pairs, differently per participant', () => {
  const config = study({ sequences: 2, dimensions: [3], stimuli: { performers: [0, 2, 3] }, practice: false, attentionCheck: false });
  assert.deepEqual(candidateSequences(config, 4).map((c) => c.take), [0, 2, 3]);
  const drawn = new Set();
  for (const id of ['q1', 'q2', 'q3', 'q4', 'q5', 'q6']) {
    const { trials } = planTrials(config, { performerCount: 4, participantId: id });
    assert.equal(trials.length, 2);
    for (const t of trials) assert.ok([0, 2, 3].includes(t.take));
    drawn.add(trials.map((t) => t.take).sort().join());
  }
  assert.ok(drawn.size >= 2, 'the draw depends on the participant');
});
