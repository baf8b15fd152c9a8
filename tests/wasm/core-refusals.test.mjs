// The core's common refusals, provoked in the built core, each get their plain sentence (web/src/ui/core-refusals.js)
// in English and Japanese, with the values rounded for people and the core's wording only in the details: a C++
// message whose wording changes fails here instead of silently falling back to the code's general sentence.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { CoreError } from '../../web/src/core/error-codes.js';
import { setLanguage } from '../../web/src/i18n/i18n.js';
import { errorMessage } from '../../web/src/ui/error-message.js';
import { messageDetails, messageText } from '../../web/src/ui/message-text.js';
import { demoTakes } from './demo-takes.mjs';
import { loadCore } from './load-core.mjs';

const RATE = 22050;
const clicks = (bpm, seconds) => {
  const x = new Float32Array(Math.round(seconds * RATE));
  for (let t = 0.25; t < seconds; t += 60 / bpm) {
    const i0 = Math.round(t * RATE);
    for (let k = 0; k < 200 && i0 + k < x.length; k++) x[i0 + k] = Math.sin(k * 0.6) * Math.exp(-k / 40);
  }
  return x;
};

/** The refusal as the page shows it, in both languages; asserts it has no core wording and no long decimals. */
async function shown(error) {
  const m = errorMessage(new CoreError(error.code, error.message));
  const text = {};
  for (const lng of ['en', 'ja']) {
    await setLanguage(lng);
    text[lng] = messageText(m);
    assert.doesNotMatch(text[lng], /[a-z]+_[a-z_]+|find_cycle|estimate_tempo/, `${lng}: core wording in "${text[lng]}"`);
    assert.doesNotMatch(text[lng], /\d\.\d{4,}/, `${lng}: a long decimal in "${text[lng]}"`);
  }
  await setLanguage('en');
  assert.deepEqual(messageDetails(m), [error.message], 'the core\'s detail is kept for "details"');
  return { key: m.key, ...text };
}

test('music too short for the slowest tempo says so, in seconds and BPM as people write them', async () => {
  const core = await loadCore();
  const r = core.trackBeats(clicks(120, 2), RATE, {});
  assert.equal(r.ok, false);
  assert.match(r.error.message, /estimate_tempo: .* too short/);
  const s = await shown(r.error);
  assert.equal(s.key, 'errors:cause.tooShortForTempo');
  assert.match(s.en, /too short to find a beat: 2 s, .*\(50 BPM\) needs 2\.4 s/);
  assert.match(s.ja, /2 秒/);
});

test('silent music says there is no beat to find', async () => {
  const core = await loadCore();
  const r = core.trackBeats(new Float32Array(RATE * 5), RATE, {});
  assert.equal(r.ok, false);
  const s = await shown(r.error);
  assert.ok(['errors:cause.silentMusic', 'errors:cause.noChange'].includes(s.key), `${s.key}: ${r.error.message}`);
});

test('too few keyposes for a cycle is no refusal: the take gets the excerpt (one rule, lowdim/prepare_comparison)', async () => {
  const { core, takes } = await demoTakes(2);
  const r = core.lowDim({ takes: [takes[0], { ...takes[1], keyposeFrames: Int32Array.from([10, 70]) }], dims: Int32Array.from([1, 2]) });
  assert.equal(r.ok, true, r.ok ? '' : r.error.message);
  assert.equal(r.takes[1].cycle.source, 'excerpt');
});
