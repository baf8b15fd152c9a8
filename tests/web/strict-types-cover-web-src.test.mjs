// Issue 26: `tsc --checkJs` with `strict` over every file of web/src, not a listed subset. The lint runs tsc with
// tsconfig.json; this holds the file to that promise, so narrowing it again to a list fails here.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { test } from 'node:test';

const text = fs.readFileSync(new URL('../../tsconfig.json', import.meta.url), 'utf8');
const config = JSON.parse(text.replace(/^\s*\/\/.*$/gm, ''));

test('tsconfig.json checks every file of web/src with strict and checkJs', () => {
  assert.equal(config.compilerOptions.strict, true);
  assert.equal(config.compilerOptions.checkJs, true);
  assert.deepEqual(config.include, ['web/src/**/*']);
  assert.equal(config.exclude, undefined, 'nothing of web/src is left out');
  assert.equal(config.files, undefined);
});
