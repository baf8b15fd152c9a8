// shared/defaults.json is the one place of the defaults: the core's options structs start from it (embedded at
// build time), the app imports it, and the CLI uses the core's structs. These tests hold all of them to it.
import '../web/support/aliases.mjs';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { test } from 'node:test';
import { loadCore, repoRoot } from './load-core.mjs';

const defaults = JSON.parse(fs.readFileSync(path.join(repoRoot, 'shared/defaults.json'), 'utf8'));
const plain = (section) => Object.fromEntries(Object.entries(section).map(([k, v]) => [k, ArrayBuffer.isView(v) ? Array.from(v) : v]));

test('the core reports the keypose and tempo defaults of shared/defaults.json, every option and no other', async () => {
  const core = await loadCore();
  const reported = core.coreDefaults();
  assert.deepEqual(plain(reported.keypose), defaults.keypose);
  assert.deepEqual(plain(reported.beats), defaults.beats);
});

test('the core sweeps the thresholds of shared/defaults.json, the height at the default global height', async () => {
  const core = await loadCore();
  const sweep = plain(core.coreDefaults().sweep);
  for (const [name, value] of Object.entries(defaults.sweep)) assert.deepEqual(sweep[name], value, name);
  assert.deepEqual(sweep.heights, [defaults.keypose.globalHeight]);
});

test('the app starts from the core defaults: app-state keypose options and sweep values', async () => {
  const core = await loadCore();
  const { DEFAULT_KEYPOSE_OPTIONS, DEFAULT_SWEEP } = await import('../../web/src/app-state.js');
  const reported = core.coreDefaults();
  assert.deepEqual({ ...DEFAULT_KEYPOSE_OPTIONS }, plain(reported.keypose));
  assert.deepEqual([...DEFAULT_SWEEP.primes], Array.from(reported.sweep.primes));
  assert.deepEqual([...DEFAULT_SWEEP.heightsAtBasePrime], Array.from(reported.sweep.heightsAtBasePrime));
});

// The CLI takes the core's structs as they start: its keyposes without options equal those with every
// threshold of defaults.json set explicitly, and a changed threshold changes them (so the comparison can fail).
test('the CLI extracts with the thresholds of shared/defaults.json when none is given', (t) => {
  const cli = path.join(repoRoot, 'build/native/keypose');
  if (!fs.existsSync(cli)) {
    if (process.env.KEYPOSE_REQUIRE_DATA === '1') throw new Error(`missing the native CLI: ${cli}`);
    t.skip(`the native CLI is not built (${cli})`);
    return;
  }
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'keypose-defaults-'));
  try {
    const synth = spawnSync(cli, ['synth', '--out', dir, '--performers', '1', '--cycles', '2'], { encoding: 'utf8' });
    assert.equal(synth.status, 0, synth.stderr);
    const take = fs.readdirSync(dir).find((f) => f.endsWith('.trc'));
    const k = defaults.keypose;
    const set = (values) => Object.entries(values).flatMap(([name, value]) => ['--set', `${name}=${value}`]);
    const explicit = {
      'global.prime': k.globalPrime, 'global.height': k.globalHeight, 'global.distance_s': k.globalDistanceS,
      'global.interval_s': k.globalIntervalS, 'local.prime': k.localPrime, 'local.height': k.localHeight,
      'local.distance_s': k.localDistanceS, 'local.interval_s': k.localIntervalS,
    };
    const run = (args) => {
      const r = spawnSync(cli, ['keyposes', path.join(dir, take), '--beats-from-motion', ...args], { encoding: 'utf8', maxBuffer: 1 << 28 });
      assert.equal(r.status, 0, r.stderr);
      const { candidates, keyposes } = JSON.parse(r.stdout);
      return { candidates, keyposes };
    };
    const implicit = run([]);
    assert.deepEqual(run([...set(explicit), '--weights', k.weights]), implicit);
    // Candidates at least 100 s apart: one global candidate is left.
    assert.equal(run(set({ ...explicit, 'global.interval_s': 100 })).candidates.global.length, 1);
    assert.ok(implicit.candidates.global.length > 1);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
});
