import assert from 'node:assert/strict';
import { test } from 'node:test';

const { contentSecurityPolicy, targetOrigin, targetBlockedBy, withPolicyMeta, DATAPIPE_ORIGIN } = await import('../../web/src/study/study-csp.js');

const directive = (policy, name) => policy.split('; ').find((d) => d.startsWith(`${name} `));

test('the base policy allows only the page\'s own origin and has no unsafe-inline or unsafe-eval', () => {
  const policy = contentSecurityPolicy();
  assert.equal(directive(policy, 'connect-src'), "connect-src 'self'");
  assert.equal(directive(policy, 'script-src'), "script-src 'self' 'wasm-unsafe-eval'");
  assert.doesNotMatch(policy, /unsafe-inline|'unsafe-eval'|\*/);
});

test('a study\'s target adds exactly its origin to connect-src and nothing to script-src', () => {
  const origin = targetOrigin({ target: 'post', endpoint: 'https://data.lab.example:8443/collect?x=1' });
  assert.equal(origin, 'https://data.lab.example:8443');
  const policy = contentSecurityPolicy([origin]);
  assert.equal(directive(policy, 'connect-src'), "connect-src 'self' https://data.lab.example:8443");
  assert.equal(directive(policy, 'script-src'), "script-src 'self' 'wasm-unsafe-eval'");
  assert.equal(targetOrigin({ target: 'datapipe', experimentId: 'abc123' }), DATAPIPE_ORIGIN);
  assert.equal(targetOrigin({ target: 'jatos' }), null, 'jatos.js and its endpoints are the serving JATOS itself');
  assert.equal(targetOrigin({ target: 'browser' }), null);
});

test('a page under the base policy is told that another origin\'s endpoint is blocked, and its own is not', () => {
  const elsewhere = { target: 'post', endpoint: 'https://pipe.example/collect' };
  assert.match(targetBlockedBy(elsewhere, 'https://study.example'), /does not allow https:\/\/pipe\.example/);
  assert.equal(targetBlockedBy({ target: 'post', endpoint: 'https://study.example/collect' }, 'https://study.example'), null);
  assert.equal(targetBlockedBy(elsewhere, 'https://study.example', ['https://pipe.example']), null);
});

test('the exported page carries the policy as the first element of its head', () => {
  const html = withPolicyMeta('<!doctype html><html><head><meta charset="utf-8"><script type="module" src="a.js"></script></head></html>', "connect-src 'self'");
  assert.match(html, /<head>\n {2}<meta http-equiv="Content-Security-Policy" content="connect-src 'self'">\s*<meta charset/);
  assert.throws(() => withPolicyMeta('<html></html>', 'x'), /no <head>/);
});
