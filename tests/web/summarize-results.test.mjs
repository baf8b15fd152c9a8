import assert from 'node:assert/strict';
import { test } from 'node:test';
import { summarizeResults } from '../../web/src/study/summarize-results.js';
import { binomialTestTwoSided } from '../../web/src/study/binomial-test.js';

const row = (participant, fields) => ({ participant_id: participant, session_id: `s-${participant}`, response_side: 'left', rt: 1000, ...fields });

test("Table 3.1's shape: per sequence and total counts of keypose choices, with the binomial test", () => {
  const rows = [];
  for (let p = 0; p < 10; p++) {
    for (const [seq, keyposeCount] of [['0-k3', 9], ['1-k3', 7]]) {
      rows.push(row(`p${p}`, { trial_kind: 'test', sequence_id: seq, stimulus_take: `Performer ${seq[0]}`, left_dimensions: 3, chose_keypose: p < keyposeCount, rt: 1000 + 100 * p }));
    }
    rows.push(row(`p${p}`, { trial_kind: 'practice', sequence_id: '0-practice', chose_keypose: false }));
    rows.push(row(`p${p}`, { trial_kind: 'attention', sequence_id: '0-check', chosen_method: 'original', attention_passed: true }));
  }
  const s = summarizeResults(rows);
  assert.equal(s.participants, 10);
  assert.deepEqual(s.sequences.map((x) => [x.id, x.keypose, x.n]), [['0-k3', 9, 10], ['1-k3', 7, 10]]);
  assert.equal(s.sequences[0].label, 'Performer 0 · 3 dims');
  assert.ok(Math.abs(s.sequences[0].pValue - 22 / 1024) < 1e-12);
  assert.deepEqual([s.total.keypose, s.total.n], [16, 20]);
  assert.equal(s.total.percent, 80);
  assert.equal(s.total.pValue, binomialTestTwoSided(16, 20).pValue);
  assert.equal(s.total.medianRtMs, 1450);
  assert.equal(s.excluded.length, 0);
});

test('a participant who failed the attention check is listed and not counted', () => {
  const rows = [
    row('good', { trial_kind: 'test', sequence_id: '0-k3', chose_keypose: true }),
    row('good', { trial_kind: 'attention', chosen_method: 'original', attention_passed: true }),
    row('bad', { trial_kind: 'test', sequence_id: '0-k3', chose_keypose: false }),
    row('bad', { trial_kind: 'attention', chosen_method: 'frozen', attention_passed: false }),
  ];
  const s = summarizeResults(rows);
  assert.deepEqual(s.excluded, [{ participant_id: 'bad', session_id: 's-bad', reason: 'chose the frozen side in the attention check' }]);
  assert.deepEqual([s.total.keypose, s.total.n, s.participants], [1, 1, 1]);
});

test('no rows: zero counts and no p-value', () => {
  const s = summarizeResults([]);
  assert.deepEqual([s.total.n, s.total.pValue, s.total.percent, s.sequences.length], [0, null, null, 0]);
});

test('results pool per condition (approach × dimensions) over performers, each with its exact binomial test', async () => {
  const { summarizeResults: summarize } = await import('../../web/src/study/summarize-results.js');
  const row = (take, dims, keypose, n) => ({ participant_id: `p${n}`, session_id: 's', trial_kind: 'test', response_side: 'left', approach: 1, dimensions: dims,
    left_dimensions: dims, sequence_id: `${take}-k${dims}`, stimulus_take: `T${take}`, chose_keypose: keypose, rt: 500 });
  const rows = [row(0, 1, true, 1), row(1, 1, false, 2), row(0, 3, true, 3), row(1, 3, true, 4), row(2, 3, true, 5)];
  const { conditions } = summarize(rows);
  assert.deepEqual(conditions.map((c) => [c.id, c.keypose, c.n]), [['1/1', 1, 2], ['1/3', 3, 3]]);
  assert.ok(Math.abs(conditions[1].pValue - 0.25) < 1e-12);  // 3 of 3 against 0.5, two-sided
  assert.equal(conditions[0].label, 'approach 1 · 1 dims');
});

test('rows of the no-reference design are a condition of their own, beside the reference design and older rows without a design', () => {
  const rows = [];
  for (let p = 0; p < 4; p++) {
    rows.push(row(`p${p}`, { trial_kind: 'test', sequence_id: '0-k2', stimulus_take: 'W', left_dimensions: 2, dimensions: 2, approach: 1, chose_keypose: true }));
    rows.push(row(`q${p}`, { trial_kind: 'test', sequence_id: '0-k2', stimulus_take: 'W', left_dimensions: 2, dimensions: 2, approach: 1, chose_keypose: p < 1, design: 'no-reference' }));
    rows.push(row(`r${p}`, { trial_kind: 'test', sequence_id: '0-k2', stimulus_take: 'W', left_dimensions: 2, dimensions: 2, approach: 1, chose_keypose: false, design: 'reference' }));
  }
  const s = summarizeResults(rows);
  assert.deepEqual(s.conditions.map((c) => [c.id, c.design, c.keypose, c.n]), [['1/2', 'reference', 4, 8], ['no-reference/1/2', 'no-reference', 1, 4]]);
  assert.equal(s.conditions[1].label, 'approach 1 · 2 dims · no original');
  assert.deepEqual(s.sequences.map((x) => [x.id, x.n]), [['0-k2', 8], ['no-reference/0-k2', 4]]);
});
