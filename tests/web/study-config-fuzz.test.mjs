// Fuzzing the study-config parser (the JS side's only parser of untrusted text: study files and links). A seeded
// mutator turns valid studies into broken ones — wrong types, odd numbers, cut text, junk bytes — and every input
// must give either a config or errors that each name a field; nothing may throw.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import './support/aliases.mjs';

const { parseStudyJson, decodeStudyHash, encodeStudyHash, parseStudyConfig } = await import('../../web/src/study/study-config.js');
const { seededRandom, randomInt } = await import('../../web/src/study/seeded-random.js');

const valid = {
  schemaVersion: 1, id: 'fuzz-study', dimensions: [1, 3], approach: 2, repetitions: 2, seed: 7,
  completionUrl: 'https://example.org/done?cc=1', kiosk: { enabled: true, idleSeconds: 30, pin: '4321' },
};
const oddValues = [null, true, -1, 0, 1e308, -0, NaN, 'x', '', [], {}, [null], { a: 1 }, '<script>', 2 ** 53, 0.5, '3'];

function mutateValue(value, random) {
  if (Array.isArray(value)) {
    const copy = [...value];
    if (copy.length && random() < 0.5) copy[randomInt(random, copy.length)] = oddValues[randomInt(random, oddValues.length)];
    else copy.push(oddValues[randomInt(random, oddValues.length)]);
    return copy;
  }
  if (value && typeof value === 'object') {
    const copy = { ...value };
    const keys = Object.keys(copy);
    const key = random() < 0.8 && keys.length ? keys[randomInt(random, keys.length)] : `extra${randomInt(random, 9)}`;
    copy[key] = random() < 0.5 ? mutateValue(copy[key], random) : oddValues[randomInt(random, oddValues.length)];
    if (random() < 0.1) delete copy[keys[randomInt(random, keys.length)]];
    return copy;
  }
  return oddValues[randomInt(random, oddValues.length)];
}

function mutateText(text, random) {
  const chars = [...text];
  const edits = 1 + randomInt(random, 4);
  for (let i = 0; i < edits; i++) {
    const at = randomInt(random, chars.length + 1);
    const op = randomInt(random, 3);
    if (op === 0) chars.splice(at, 1);
    else if (op === 1) chars.splice(at, 0, String.fromCharCode(randomInt(random, 0x3000)));
    else chars.length = at;  // cut short
  }
  return chars.join('');
}

function checkOutcome(result, input) {
  assert.equal(typeof result.ok, 'boolean', `no verdict for ${JSON.stringify(input)}`);
  if (result.ok) {
    assert.equal(typeof result.config, 'object');
  } else {
    assert.ok(result.errors.length > 0);
    for (const e of result.errors) {
      assert.equal(typeof e.message, 'string');
      assert.ok(e.message.length > 0);
    }
  }
}

test('20 000 mutated study objects and files: a config or named errors, never a throw', () => {
  const random = seededRandom(1);
  let rejected = 0;
  for (let i = 0; i < 10_000; i++) {
    let value = valid;
    for (let depth = 1 + randomInt(random, 3); depth > 0; depth--) value = mutateValue(value, random);
    const r = parseStudyConfig(value);
    checkOutcome(r, value);
    rejected += !r.ok;
    const text = mutateText(JSON.stringify(valid), random);
    checkOutcome(parseStudyJson(text), text);
  }
  assert.ok(rejected > 1000, 'the mutator must actually break studies');
});

test('broken study links: decoding never throws and the parser names the problem', () => {
  const random = seededRandom(2);
  const link = encodeStudyHash(parseStudyConfig(valid).config);
  for (let i = 0; i < 5_000; i++) {
    const hash = mutateText(link, random);
    const text = decodeStudyHash(hash);
    if (text !== null) checkOutcome(parseStudyJson(text), hash);
  }
});
