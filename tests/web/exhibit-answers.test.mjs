import assert from 'node:assert/strict';
import { test } from 'node:test';
import { exhibitAnswerRow } from '../../web/src/exhibit/exhibit-answer-row.js';
import { visitorFeedback } from '../../web/src/exhibit/visitor-feedback.js';
import { summarizeResults } from '../../web/src/study/summarize-results.js';

const answer = (sessionId, answerNumber, keyposeSide, responseSide) => exhibitAnswerRow({
  sessionId, answerNumber, take: { name: 'Performer 1', index: 0 }, dims: 3, approach: 1, keyposeSide, responseSide, rtMs: 1500.4,
});

test('an exhibit answer chose the keypose version exactly when the tapped side is the keypose side', () => {
  const kept = answer('v1', 0, 'left', 'left');
  const other = answer('v1', 1, 'left', 'right');
  assert.deepEqual([kept.chose_keypose, kept.chosen_method, kept.right_method], [true, 'keypose', 'uniform']);
  assert.deepEqual([other.chose_keypose, other.chosen_method], [false, 'uniform']);
  assert.equal(kept.rt, 1500);
});

test("the visitor's sentence: their keypose choices of their answers, and the share of every visitor's answers", () => {
  const rows = [
    answer('v1', 0, 'left', 'left'), answer('v1', 1, 'right', 'right'), answer('v1', 2, 'left', 'right'), answer('v1', 3, 'right', 'right'),
    answer('v0', 0, 'left', 'left'), answer('v0', 1, 'left', 'left'), answer('v0', 2, 'right', 'left'),
  ];
  // v1: 3 of 4; everyone: 5 of 7 = 71 %.
  assert.deepEqual(visitorFeedback(rows, 'v1'), { chosen: 3, answered: 4, percent: 71, total: 7 });
  assert.deepEqual(visitorFeedback([], 'v1'), { chosen: 0, answered: 0, percent: null, total: 0 });
});

test("the owner's results count exhibit answers as the study's test trials, one visitor a participant", () => {
  const rows = [answer('v1', 0, 'left', 'left'), answer('v1', 1, 'left', 'right'), answer('v2', 0, 'right', 'right')];
  const s = summarizeResults(rows);
  assert.equal(s.participants, 2);
  assert.deepEqual([s.total.keypose, s.total.n], [2, 3]);
  assert.deepEqual(s.conditions.map((c) => c.id), ['1/3']);
});
