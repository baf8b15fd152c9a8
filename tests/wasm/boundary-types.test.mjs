// The type check in `npm run lint` (tsconfig.json, web/src/core/boundary.d.ts) fails on a worker message whose
// fields do not match its declaration: tsc run over fixtures/messages-against-boundary.js, whose one matching
// call passes and whose two mismatched ones fail.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { test } from 'node:test';
import { repoRoot } from './load-core.mjs';

test('tsc refuses a misspelt message argument and a result field the boundary does not declare, and only those', () => {
  const tsc = path.join(repoRoot, 'node_modules/typescript/bin/tsc');
  const r = spawnSync(process.execPath, [tsc, '-p', path.join(repoRoot, 'tests/wasm/fixtures/tsconfig.json')], { encoding: 'utf8' });
  const errors = r.stdout.split('\n').filter((line) => /error TS\d+/.test(line));
  assert.notEqual(r.status, 0, 'tsc accepted the mismatched messages');
  assert.equal(errors.length, 2, errors.join('\n'));
  assert.match(errors[0], /messages-against-boundary\.js\(14,.*'beatTime' does not exist/);
  assert.match(errors[1], /messages-against-boundary\.js\(19,.*'txt' does not exist/);
});
