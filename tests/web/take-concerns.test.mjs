// A performer card shows ⚠ only when something is missing or unsure, not for the notes every take of its kind gets.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import './support/aliases.mjs';

const { MARKER_COUNT } = await import('../../web/src/body-model.js');
const { concerningWarnings, takeNeedsAttention } = await import('../../web/src/ui/take-concerns.js');

const all = () => new Array(MARKER_COUNT).fill(1);

test('a take with all 33 markers and only notes (virtual markers, turned upright, size in its unit) has no ⚠', () => {
  const warnings = [
    'all 33 body markers are virtual, synthesised from 31 skeleton joints (cmu); 20 rest on the source\'s joints',
    'the body\'s up direction is the file\'s +Y: turned upright (head above the feet)',
    'size from the file\'s unit (cm): 1.70 m became 1.70 m tall',
  ];
  assert.deepEqual(concerningWarnings(warnings), []);
  assert.equal(takeNeedsAttention({ found: all(), warnings }), false);
});

test('a missing marker or a warning that is a concern shows ⚠', () => {
  const found = all();
  found[3] = 0;
  assert.equal(takeNeedsAttention({ found, warnings: [] }), true);
  assert.equal(takeNeedsAttention({ found: all(), warnings: ['TRC line 3: no Units value; assumed mm'] }), true);
  assert.equal(takeNeedsAttention({ found: all(), warnings: ['120 frames have an invalid body joint: their markers are interpolated'] }), true);
});
