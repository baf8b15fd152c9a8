import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { ErrorCode } from '../../web/src/core/error-codes.js';
import { loadCore, repoRoot } from './load-core.mjs';

test('version() matches package.json', async () => {
  const core = await loadCore();
  const pkg = JSON.parse(fs.readFileSync(path.join(repoRoot, 'package.json'), 'utf8'));
  assert.equal(core.version(), pkg.version);
});

test('the error codes of result.h and of the JS client are the same closed list', async () => {
  const core = await loadCore();
  const jsCoreCodes = Object.values(ErrorCode).filter((c) => !['worker_crashed', 'aborted'].includes(c));
  assert.deepEqual([...core.errorCodes()].sort(), jsCoreCodes.sort());
});
