import assert from 'node:assert/strict';
import fs from 'node:fs';
import { test } from 'node:test';
import './support/aliases.mjs';

const { parseStudyConfig, parseStudyJson, encodeStudyHash, decodeStudyHash, compactStudyConfig, studySchema } = await import('../../web/src/study/study-config.js');

const messages = (r) => r.errors.map((e) => e.message);

test('a minimal study gets the documented defaults: every performer, 3 dimensions, approach 1', () => {
  const r = parseStudyConfig({ schemaVersion: 1, id: 'x' });
  assert.ok(r.ok);
  assert.deepEqual(r.config.dimensions, [3]);
  assert.equal(r.config.approach, 1);
  assert.equal(r.config.repetitions, 1);
  assert.equal(r.config.playsPerTrial, 2);
  assert.equal(r.config.stimuli.source, 'demo');
  assert.equal(r.config.stimuli.performers, undefined);
  assert.deepEqual(r.config.kiosk, { enabled: false, idleSeconds: 90, pin: '0000' });
  assert.equal(r.config.practice && r.config.attentionCheck && r.config.askWhatLookedAt, true);
});

test('each wrong field is named with what is wrong and what was found', () => {
  const r = parseStudyConfig({ schemaVersion: 1, id: 'bad id!', dimensions: [3, 0], approach: 3, repetitions: 1.5, colour: 'red', kiosk: { pin: '12' } });
  assert.equal(r.ok, false);
  const m = messages(r);
  assert.ok(m.some((x) => x.startsWith('id does not have the expected form')), m.join('\n'));
  assert.ok(m.includes('dimensions[1] must be a whole number from 1 to 20, got 0'), m.join('\n'));
  assert.ok(m.includes('approach must be one of 1, 2, got 3'), m.join('\n'));
  assert.ok(m.includes('repetitions must be a whole number from 1 to 10, got 1.5'), m.join('\n'));
  assert.ok(m.some((x) => x.startsWith('colour is not a known field (known: schemaVersion, id, title')), m.join('\n'));
  assert.ok(m.some((x) => x.startsWith('kiosk.pin does not have the expected form')), m.join('\n'));
  assert.deepEqual(r.errors.map((e) => e.path).sort(), ['approach', 'colour', 'dimensions[1]', 'id', 'kiosk.pin', 'repetitions']);
});

test('missing required fields, the wrong schema version, duplicate entries and a non-object are refused', () => {
  assert.deepEqual(messages(parseStudyConfig({})), ['schemaVersion is missing', 'id is missing']);
  assert.deepEqual(messages(parseStudyConfig({ schemaVersion: 2, id: 'a' })), ['schemaVersion must be 1, got 2']);
  assert.deepEqual(messages(parseStudyConfig({ schemaVersion: 1, id: 'a', dimensions: [3, 3] })), ['dimensions lists the same entry twice: [3,3]']);
  assert.deepEqual(messages(parseStudyConfig([1])), ['the study must be an object, got [1]']);
});

test('performer indices and the number of sequences are checked against the stimuli', () => {
  const r = parseStudyConfig({ schemaVersion: 1, id: 'a', stimuli: { performers: [0, 9] }, sequences: 5 }, { performerCount: 8 });
  assert.deepEqual(messages(r), [
    'stimuli.performers[1] is performer 9, but the stimuli have only 8 (0 to 7)',
    'sequences is 5, but the performers × dimensions give only 2',
  ]);
  assert.ok(parseStudyConfig({ schemaVersion: 1, id: 'a', sequences: 16, dimensions: [1, 3] }, { performerCount: 8 }).ok);
});

test('completion URL and endpoint must be http(s) addresses', () => {
  const r = parseStudyConfig({ schemaVersion: 1, id: 'a', completionUrl: 'javascript:alert(1)', postEndpoint: 'not a url' });
  assert.deepEqual(messages(r), ['completionUrl must be an http(s) address, got "javascript:alert(1)"', 'postEndpoint must be an http(s) address, got "not a url"']);
  assert.ok(parseStudyConfig({ schemaVersion: 1, id: 'a', completionUrl: 'https://app.prolific.com/submissions/complete?cc=C1' }).ok);
});

test('a JSON syntax error is reported as such', () => {
  const r = parseStudyJson('{"schemaVersion": 1,');
  assert.equal(r.ok, false);
  assert.match(r.errors[0].message, /^the study file is not valid JSON: /);
});

test('a study survives the link (hash) round trip, with non-ASCII text, and the link leaves defaults out', () => {
  const { config } = parseStudyConfig({ schemaVersion: 1, id: 'trip', title: 'Tanz – welche Bewegung? 舞', seed: 42, dimensions: [1, 3] });
  const hash = encodeStudyHash(config);
  assert.match(hash, /^study=[A-Za-z0-9_-]+$/);
  const back = parseStudyJson(decodeStudyHash(`#${hash}`));
  assert.ok(back.ok);
  assert.deepEqual(back.config, config);
  assert.deepEqual(Object.keys(compactStudyConfig(config)).sort(), ['dimensions', 'id', 'schemaVersion', 'seed', 'title']);
  assert.equal(decodeStudyHash('#other=1'), null);
  assert.equal(parseStudyJson(decodeStudyHash('#study=%%%')).ok, false);
});

test('the schema file on disk is the one the parser uses, and every property documents itself', () => {
  const onDisk = JSON.parse(fs.readFileSync(new URL('../../shared/study-schema.json', import.meta.url), 'utf8'));
  assert.deepEqual(studySchema, onDisk);
  for (const [key, property] of Object.entries(onDisk.properties)) {
    if (key.startsWith('$') || key === 'schemaVersion' || key === 'id') continue;
    assert.ok(property.default !== undefined || property.description, `${key} has neither a default nor a description`);
  }
});

test('a study text may be one string or one text per language, in the title, consent, instructions, end text and kiosk consent', () => {
  const r = parseStudyConfig({
    schemaVersion: 1, id: 'texts', title: { en: 'Dance', ja: '踊り' }, consentText: 'One text for all', instructionsText: { ja: '説明' },
    finishedText: { en: 'Bye' }, kiosk: { enabled: true, consentText: { en: 'Welcome', ja: 'ようこそ' } },
  });
  assert.ok(r.ok, r.errors?.map((e) => e.message).join('\n'));
  assert.deepEqual(r.config.title, { en: 'Dance', ja: '踊り' });
  assert.equal(r.config.consentText, 'One text for all');
  assert.deepEqual(r.config.kiosk.consentText, { en: 'Welcome', ja: 'ようこそ' });
  // Without a title the page shows its built-in one in the participant's language: no English default is filled in.
  assert.equal(parseStudyConfig({ schemaVersion: 1, id: 'x' }).config.title, undefined);
});

test('a study text of a wrong shape is told by its field: not text, an unknown language, a language that is not text, none given, too long', () => {
  const wrong = (fields) => messages(parseStudyConfig({ schemaVersion: 1, id: 'a', ...fields }));
  assert.deepEqual(wrong({ consentText: 42 }), ['consentText must be text or an object with one text per language ("en", "ja"), got 42']);
  assert.deepEqual(wrong({ title: ['Dance'] }), ['title must be text or an object with one text per language ("en", "ja"), got ["Dance"]']);
  assert.deepEqual(wrong({ instructionsText: { en: 'Hi', fr: 'Salut' } }), ['instructionsText.fr is not a known field (known: en, ja)']);
  assert.deepEqual(wrong({ title: { ja: 3 } }), ['title.ja must be text, got 3']);
  assert.deepEqual(wrong({ kiosk: { consentText: {} } }),
    ['kiosk.consentText gives no text in any language: give "en" or "ja" (or one text for every language), or leave it out']);
  assert.deepEqual(wrong({ finishedText: { en: '  ', ja: '' } }),
    ['finishedText gives no text in any language: give "en" or "ja" (or one text for every language), or leave it out']);
  assert.deepEqual(wrong({ title: { en: 'x'.repeat(201) } }), ['title.en must be at most 200 characters long, got 201']);
});

test('the schema file describes both shapes of a study text (one string, or one per language)', () => {
  const file = JSON.parse(fs.readFileSync(new URL('../../shared/study-schema.json', import.meta.url), 'utf8'));
  for (const name of ['shortText', 'longText']) {
    assert.deepEqual(file.$defs[name].anyOf.map((b) => b.type), ['string', 'object'], name);
    assert.deepEqual(Object.keys(file.$defs[name].anyOf[1].properties), ['en', 'ja'], name);
  }
  assert.equal(studySchema.properties.consentText.$ref, '#/$defs/longText');
  assert.equal(studySchema.properties.kiosk.properties.consentText.$ref, '#/$defs/longText');
});

test('the messages follow the page\'s language and still name the field as the file spells it', async () => {
  const { setLanguage } = await import('../../web/src/i18n/i18n.js');
  await setLanguage('ja');
  try {
    assert.deepEqual(messages(parseStudyConfig({ schemaVersion: 1, id: 'a', repetitions: 0, consentText: 42 })), [
      'repetitions は1〜10 の整数にしてください（値：0）',
      'consentText はテキストまたは言語ごとのテキストを持つオブジェクト（"en", "ja"）にしてください（値：42）',
    ]);
  } finally {
    await setLanguage('en');
  }
  assert.deepEqual(messages(parseStudyConfig({ schemaVersion: 1, id: 'a', repetitions: 0 })), ['repetitions must be a whole number from 1 to 10, got 0']);
});

test('the design, the question and the answer buttons are carried by the study file; a file without them is the reference design', async () => {
  const older = parseStudyConfig({ schemaVersion: 1, id: 'older' });
  assert.equal(older.config.design, 'reference');
  assert.equal(older.config.question, undefined);
  const r = parseStudyConfig({ schemaVersion: 1, id: 'natural', design: 'no-reference', question: { en: 'Which one dances more naturally?', ja: 'どちらが自然？' },
    answerLabels: { left: 'Left one', right: { ja: '右' } }, studyUrl: 'https://lab.example.org/natural/' });
  assert.ok(r.ok, JSON.stringify(r.errors));
  assert.equal(r.config.design, 'no-reference');
  assert.deepEqual(r.config.answerLabels, { left: 'Left one', right: { ja: '右' } });
  const back = parseStudyJson(JSON.stringify(compactStudyConfig(r.config)));
  assert.deepEqual(back.config, r.config);
  const wrong = parseStudyConfig({ schemaVersion: 1, id: 'w', design: 'middle', answerLabels: { up: 'x', left: { fr: 'gauche' } }, question: 5, studyUrl: 'lab.example.org' });
  assert.deepEqual(wrong.errors.map((e) => e.path).sort(), ['answerLabels.left.fr', 'answerLabels.up', 'design', 'question']);
  assert.ok(messages(wrong).includes('design must be one of "reference", "no-reference", got "middle"'), messages(wrong).join('\n'));
  // studyUrl is checked once the schema's checks pass (like completionUrl).
  assert.deepEqual(messages(parseStudyConfig({ schemaVersion: 1, id: 'w', studyUrl: 'lab.example.org' })), ['studyUrl must be an http(s) address, got "lab.example.org"']);
  const { freshStudyId, defaultStudyConfig } = await import('../../web/src/study/study-config.js');
  const id = freshStudyId(new Date('2026-12-25T12:00:00Z'), new Uint8Array([1, 2, 255]));
  assert.equal(id, 'study-20261225-0102ff');
  assert.ok(parseStudyConfig({ schemaVersion: 1, id: freshStudyId() }).ok);
  assert.notEqual(freshStudyId(), defaultStudyConfig.id);
});
