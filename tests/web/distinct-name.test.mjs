import assert from 'node:assert/strict';
import { test } from 'node:test';
import { distinctName } from '../../web/src/distinct-name.js';

test('a take name already in use gets the next free number; a new one stays as it is', () => {
  assert.equal(distinctName('skeletons', []), 'skeletons');
  assert.equal(distinctName('skeletons', ['skeletons']), 'skeletons (2)');
  assert.equal(distinctName('skeletons', ['skeletons', 'skeletons (2)', 'skeletons (3)']), 'skeletons (4)');
  assert.equal(distinctName('skeletons', ['skeletons (2)']), 'skeletons');
});
