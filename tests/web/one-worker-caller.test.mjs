// The page has one caller of the core worker, the analysis session (web/src/session/): views and loaders send
// it intents and never post to the worker themselves (docs/architecture.md, "The web side"). This scans every
// module of web/src for the ways a module could reach the worker: importing the client or the message list,
// starting a worker of core-worker.js, or posting a core message.
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../web/src');
const SESSION = 'session/';
const CORE = 'core/';  // the client, the worker and the message list themselves

/** Every .js module under web/src, as [path relative to web/src, source]. */
function modules(dir = root) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const full = path.join(dir, entry.name);
    if (entry.isDirectory()) return modules(full);
    return entry.name.endsWith('.js') ? [[path.relative(root, full).split(path.sep).join('/'), readFileSync(full, 'utf8')]] : [];
  });
}

// The ways to the worker, each with what it looks like in a module's source.
const WAYS = [
  ['imports the core client', /from\s+['"][^'"]*core\/core-client\.js['"]/],
  ['imports the worker messages', /from\s+['"][^'"]*core\/messages\.js['"]/],
  ['starts a core worker', /new\s+Worker\s*\(\s*new\s+URL\s*\(\s*['"][^'"]*core-worker\.js['"]/],
  ['posts a core message', /\.call\(\s*CoreMessage\./],
];

/** [module, way] for every module outside the session and the core that has a way to the worker. */
function callersOutsideTheSession(list) {
  return list.flatMap(([file, source]) => (file.startsWith(SESSION) || file.startsWith(CORE) ? []
    : WAYS.filter(([, pattern]) => pattern.test(source)).map(([way]) => `${file} ${way}`)));
}

test('no module outside web/src/session/ imports the core client or its messages, starts a core worker or posts to it', () => {
  const list = modules();
  assert.ok(list.length > 50, `web/src has its modules (found ${list.length})`);
  assert.deepEqual(callersOutsideTheSession(list), []);
});

test('the session module is the one that starts the core worker, once', () => {
  const starters = modules().filter(([, source]) => WAYS[2][1].test(source)).map(([file]) => file);
  assert.deepEqual(starters, ['session/analysis-session.js']);
});

test('the scan sees each way to the worker (a view that posted a message would fail the first test)', () => {
  const view = [
    ['lowdim/some-view.js', "import { CoreMessage } from '../core/messages.js';\nawait core.call(CoreMessage.LOW_DIM, args);"],
    ['study/some-page.js', "import { CoreClient } from '../core/core-client.js';\nnew Worker(new URL('../core/core-worker.js', import.meta.url));"],
    ['session/analysis-session.js', "import { CoreClient } from '../core/core-client.js';"],
  ];
  assert.deepEqual(callersOutsideTheSession(view), [
    'lowdim/some-view.js imports the worker messages', 'lowdim/some-view.js posts a core message',
    'study/some-page.js imports the core client', 'study/some-page.js starts a core worker',
  ]);
});
