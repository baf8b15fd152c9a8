// Fuzzing the study-config parser (the JS side's only parser of untrusted text: study files and links). A seeded
// mutator turns valid studies into broken ones — wrong types, odd numbers, cut text, junk bytes — and every input
// must give either a config or errors that each name a field: the error's path is a field path, its message
// starts with that path, and for a mutated object the path is a field the mutator changed (or inside it, or the
// list or object holding it); nothing may throw.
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

const join = (path, key) => (path ? `${path}.${key}` : key);

/** A mutated copy of `value` and the paths of the fields it changed ('' for the value itself). */
function mutateValue(value, random, path = '') {
  if (Array.isArray(value)) {
    const copy = [...value];
    const at = copy.length && random() < 0.5 ? randomInt(random, copy.length) : copy.length;
    copy[at] = oddValues[randomInt(random, oddValues.length)];
    return { value: copy, paths: [`${path}[${at}]`] };
  }
  if (value && typeof value === 'object') {
    const copy = { ...value };
    const keys = Object.keys(copy);
    const key = random() < 0.8 && keys.length ? keys[randomInt(random, keys.length)] : `extra${randomInt(random, 9)}`;
    const paths = [];
    if (random() < 0.5) {
      const inner = mutateValue(copy[key], random, join(path, key));
      copy[key] = inner.value;
      paths.push(...inner.paths);
    } else {
      copy[key] = oddValues[randomInt(random, oddValues.length)];
      paths.push(join(path, key));
    }
    if (random() < 0.1 && keys.length) {
      const gone = keys[randomInt(random, keys.length)];
      delete copy[gone];
      paths.push(join(path, gone));
    }
    return { value: copy, paths };
  }
  return { value: oddValues[randomInt(random, oddValues.length)], paths: [path] };
}

// A field path as the parser writes them: names joined by dots, list indices in brackets.
const FIELD_PATH = /^[A-Za-z$][\w$]*(\[\d+\])*(\.[A-Za-z$][\w$]*(\[\d+\])*)*$/;
// The error's path is the changed field, a field inside it, or the list or object holding it.
const related = (errorPath, changed) => changed === '' || errorPath === changed
  || errorPath.startsWith(`${changed}.`) || errorPath.startsWith(`${changed}[`)
  || changed.startsWith(`${errorPath}.`) || changed.startsWith(`${errorPath}[`);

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

/**
 * A verdict, and errors that name their field: a message that starts with the error's path (or says the whole
 * study, or the file); with `changed` (the mutated paths), each path is a field path and one of them or related to one.
 */
function checkOutcome(result, input, changed) {
  assert.equal(typeof result.ok, 'boolean', `no verdict for ${JSON.stringify(input)}`);
  if (result.ok) {
    assert.equal(typeof result.config, 'object');
    return;
  }
  assert.ok(result.errors.length > 0);
  for (const e of result.errors) {
    const where = `${JSON.stringify(e)} for ${JSON.stringify(input)}`;
    assert.equal(typeof e.message, 'string');
    const whole = { '(the study)': 'the study', '(the file)': 'the study file' }[e.path];
    assert.ok(e.message.startsWith(whole ?? `${e.path} `), `the message does not name its field: ${where}`);
    if (changed) {
      // (the mutator's own keys are names; a mutated text can make any key)
      assert.ok(whole !== undefined || FIELD_PATH.test(e.path), `not a field path: ${where}`);
      const path = e.path === '(the study)' ? '' : e.path;
      assert.ok(changed.some((c) => related(path, c)), `${e.path} was not changed (changed: ${changed.join(', ')}): ${where}`);
    }
  }
}

test('20 000 mutated study objects and files: a config or named errors, never a throw', () => {
  const random = seededRandom(1);
  let rejected = 0;
  for (let i = 0; i < 10_000; i++) {
    let value = valid;
    const changed = [];
    for (let depth = 1 + randomInt(random, 3); depth > 0; depth--) {
      const mutated = mutateValue(value, random);
      value = mutated.value;
      changed.push(...mutated.paths);
    }
    const r = parseStudyConfig(value);
    checkOutcome(r, value, changed);
    rejected += !r.ok;
    const text = mutateText(JSON.stringify(valid), random);
    checkOutcome(parseStudyJson(text), text);
  }
  assert.ok(rejected > 1000, 'the mutator must actually break studies');
});

test('the path check itself: an error blamed on a field the mutator did not change is caught', () => {
  const r = parseStudyConfig({ ...valid, repetitions: 0 });
  assert.doesNotThrow(() => checkOutcome(r, {}, ['repetitions']));
  assert.throws(() => checkOutcome(r, {}, ['seed']), /repetitions was not changed/);
  assert.throws(() => checkOutcome({ ok: false, errors: [{ path: 'repetitions', message: 'must be 1 to 10' }] }, {}), /does not name its field/);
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
