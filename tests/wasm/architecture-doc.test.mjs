// docs/architecture.md's table of boundary functions is what the wasm module exports: the same names (both
// directions) with the same number of arguments, so the page that says what crosses the boundary stays true.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { loadCore, repoRoot } from './load-core.mjs';

/** {name → argument count} of the rows "| `name(a, b?)` | ..." in the section on the WASM boundary. */
function documentedFunctions() {
  const doc = fs.readFileSync(path.join(repoRoot, 'docs/architecture.md'), 'utf8');
  const section = doc.split(/^## /m).find((s) => s.startsWith('The WASM boundary'));
  assert.ok(section, 'docs/architecture.md has no section "The WASM boundary"');
  const documented = new Map();
  for (const [, name, args] of section.matchAll(/^\| `(\w+)\(([^)]*)\)` \|/gm)) {
    documented.set(name, args.trim() === '' ? 0 : args.split(',').length);
  }
  return documented;
}

/** {name → argument count} of the module's embind functions (embind marks each with its argCount). */
function exportedFunctions(core) {
  const exported = new Map();
  for (const [name, value] of Object.entries(core)) {
    if (typeof value === 'function' && typeof value.argCount === 'number') exported.set(name, value.argCount);
  }
  return exported;
}

test('the boundary functions of docs/architecture.md are the ones the wasm module exports, with their arity', async () => {
  const documented = documentedFunctions();
  const exported = exportedFunctions(await loadCore());
  assert.ok(exported.size > 5, `found only ${exported.size} embind functions on the module`);
  const undocumented = [...exported.keys()].filter((name) => !documented.has(name));
  const missing = [...documented.keys()].filter((name) => !exported.has(name));
  assert.deepEqual(undocumented, [], 'exported by the module but not in docs/architecture.md');
  assert.deepEqual(missing, [], 'in docs/architecture.md but not exported by the module');
  for (const [name, count] of exported) assert.equal(documented.get(name), count, `${name}: arguments documented vs exported`);
});

test('the boundary table of docs/architecture.md is one table: no blank line splits its rows', () => {
  const doc = fs.readFileSync(path.join(repoRoot, 'docs/architecture.md'), 'utf8');
  const section = doc.split(/^## /m).find((s) => s.startsWith('The WASM boundary'));
  const lines = section.split('\n');
  const rows = lines.map((line, i) => (line.startsWith('|') ? i : -1)).filter((i) => i >= 0);
  assert.ok(rows.length > 2);
  assert.equal(rows[rows.length - 1] - rows[0] + 1, rows.length, 'the table has lines that are not rows between its rows');
});
