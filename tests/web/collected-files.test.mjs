// Reading back what a study collected: the endpoint's JSON Lines and CSV (as data-writers.js writes them), JATOS's
// results (text and .zip), DataPipe's one-file-per-row JSON from the OSF; each row counted once per row_id, and
// what cannot be read is named with its file (and line).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { zipSync } from 'fflate';
import './support/aliases.mjs';

const { describeRows, readCollectedFiles, readCollectedText } = await import('../../web/src/study/collected-files.js');
const { toCsv, toJsonLines } = await import('../../web/src/study/data-writers.js');
const { TRIAL_COLUMNS } = await import('../../web/src/study/trial-row.js');
const { summarizeResults } = await import('../../web/src/study/summarize-results.js');

const encode = (text) => new TextEncoder().encode(text);

// Rows as a session writes them: consent, a practice, two tests, the attention check, per participant.
function sessionRows(participant, choices, { design = 'reference', passed = true } = {}) {
  const base = { study_id: 'waltz', participant_id: participant, session_id: `se-${participant}`, platform: 'prolific', condition: 'A', seed: 1, approach: 1, kiosk: false, design };
  const ab = (n, kind, fields) => ({ ...base, trial_type: 'ab-motion', trial_number: n, trial_kind: kind, row_id: `waltz/${participant}/se-${participant}/t${n}`,
    rt: 1200 + n, response_side: 'left', left_dimensions: 2, right_dimensions: 2, dimensions: 2, is_practice: kind === 'practice', is_attention_check: kind === 'attention', ...fields });
  return [
    { ...base, trial_type: 'html-button-response', trial_kind: 'consent', row_id: `waltz/${participant}/se-${participant}/consent`, response: 0, consented: true, rt: 900 },
    ab(1, 'practice', { sequence_id: '0-practice', chose_keypose: true, attention_passed: null }),
    ...choices.map((chose, i) => ab(2 + i, 'test', { sequence_id: '0-k2', stimulus_take: 'DANCE_W_14', chose_keypose: chose, attention_passed: null, chosen_method: chose ? 'keypose' : 'uniform' })),
    ab(9, 'attention', { sequence_id: '0-check', chose_keypose: null, attention_passed: passed, chosen_method: passed ? 'original' : 'frozen' }),
  ];
}
const threeParticipants = () => [...sessionRows('p1', [true, true]), ...sessionRows('p2', [true, false]), ...sessionRows('p3', [false, true], { passed: false })];

test('the endpoint\'s JSON Lines read back as the rows sent, and their participants and trials are counted', () => {
  const rows = threeParticipants();
  const read = readCollectedFiles([{ name: 'collect.jsonl', bytes: encode(toJsonLines(rows)) }]);
  assert.deepEqual(read.rows, rows);
  assert.deepEqual(read.files, [{ name: 'collect.jsonl', format: 'jsonl', rows: rows.length }]);
  assert.deepEqual(read.problems, []);
  assert.deepEqual(describeRows(read.rows), { participants: 3, sessions: 3, trials: 12, studies: ['waltz'] });
});

test('a CSV export reads back to the typed values it was written from (booleans, numbers, empty as null)', () => {
  const rows = threeParticipants();
  const { rows: back, files } = readCollectedFiles([{ name: 'waltz-trials.csv', bytes: encode(toCsv(rows, TRIAL_COLUMNS)) }]);
  assert.equal(files[0].format, 'csv');
  assert.equal(back.length, rows.length);
  for (const [i, row] of rows.entries()) {
    for (const [key, value] of Object.entries(row)) assert.deepEqual(back[i][key], value, `row ${i} ${key}`);
  }
  assert.deepEqual(summarizeResults(back), summarizeResults(rows));
});

test('JATOS results as text: batches appended twice (a lost acknowledgement) are counted once', () => {
  const rows = sessionRows('p1', [true, false]);
  const text = `${toJsonLines(rows.slice(0, 3))}${toJsonLines(rows.slice(0, 3))}\n${toJsonLines(rows.slice(3))}`;
  const read = readCollectedFiles([{ name: 'jatos_results_20261225.txt', bytes: encode(text) }]);
  assert.deepEqual(read.rows, rows);
  assert.equal(read.duplicates, 3);
});

test("JATOS's results archive and an OSF folder of DataPipe files (one JSON row each) are read file by file", () => {
  const p1 = sessionRows('p1', [true, true]);
  const p2 = sessionRows('p2', [false, false]);
  const jrzip = zipSync({
    'study_result_11/': new Uint8Array(0),
    'study_result_11/comp-result_21/data.txt': encode(toJsonLines(p1)),
    'study_result_12/comp-result_22/data.txt': encode(toJsonLines(p2)),
    '__MACOSX/study_result_11/._data.txt': new Uint8Array([0, 5, 22, 7]),
  });
  const jatos = readCollectedFiles([{ name: 'results.jrzip', bytes: jrzip }]);
  assert.deepEqual(jatos.rows, [...p1, ...p2]);
  assert.deepEqual(jatos.files.map((f) => f.name), ['results.jrzip: study_result_11/comp-result_21/data.txt', 'results.jrzip: study_result_12/comp-result_22/data.txt']);
  assert.deepEqual(jatos.problems, []);

  const pipeFiles = p2.map((row) => ({ name: `${row.row_id.replace(/[^\w.-]+/g, '_')}.json`, bytes: encode(JSON.stringify(row)) }));
  const osf = readCollectedFiles([...pipeFiles, { name: 'osfstorage-archive.zip', bytes: zipSync(Object.fromEntries(pipeFiles.map((f) => [`osfstorage/${f.name}`, f.bytes]))) }]);
  assert.deepEqual(osf.rows, p2);
  assert.equal(osf.duplicates, p2.length);
  assert.deepEqual(describeRows(osf.rows).participants, 1);
});

test('what cannot be read is named by file and line, and the rest is still counted', () => {
  const rows = sessionRows('p1', [true]);
  const lines = toJsonLines(rows).split('\n');
  lines.splice(2, 0, '{"trial_type": "ab-motion", cut off');
  const read = readCollectedFiles([
    { name: 'collect.jsonl', bytes: encode(lines.join('\n')) },
    { name: 'study.json', bytes: encode(JSON.stringify({ schemaVersion: 1, id: 'waltz' })) },
    { name: 'notes.csv', bytes: encode('name,comment\r\nAnn,fine\r\n') },
    { name: 'audio.mp3', bytes: new Uint8Array([0xff, 0xfb, 0x90, 0xc4, 0x00]) },
    { name: 'broken.zip', bytes: new Uint8Array([0x50, 0x4b, 0x03, 0x04, 1, 2, 3]) },
  ]);
  assert.deepEqual(read.rows, rows);
  assert.deepEqual(read.problems.map((p) => [p.file, p.what, p.line]), [
    ['collect.jsonl', 'notJson', 3], ['study.json', 'noRows', undefined], ['notes.csv', 'noRows', undefined],
    ['audio.mp3', 'notText', undefined], ['broken.zip', 'notZip', undefined]]);
});

test('one text is told by its content: a JSON array of rows, a BOM before CSV, an empty file', () => {
  const rows = sessionRows('p1', [true]);
  assert.deepEqual(readCollectedText(JSON.stringify(rows, null, 2)).rows, rows);
  assert.equal(readCollectedText(`\uFEFF${toCsv(rows, TRIAL_COLUMNS)}`).rows.length, rows.length);
  assert.deepEqual(readCollectedText('  \n'), { format: 'empty', rows: [], problems: [] });
});
