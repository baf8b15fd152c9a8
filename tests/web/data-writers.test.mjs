import assert from 'node:assert/strict';
import { test } from 'node:test';
import { toCsv, toJsonLines } from '../../web/src/study/data-writers.js';
import { readCsvRows } from './support/read-csv.mjs';

const readCsv = readCsvRows;

test('CSV quotes commas, quotes, line breaks and edge spaces, and reads back to the same text', () => {
  const rows = [
    { a: 'plain', b: 'with, comma', c: 'say "hi"' },
    { a: 'two\nlines', b: ' padded ', c: 'cr\r\nlf' },
    { a: 12.5, b: true, c: null },
  ];
  const csv = toCsv(rows, ['a', 'b', 'c']);
  assert.ok(csv.startsWith('a,b,c\r\nplain,"with, comma","say ""hi"""\r\n'), csv);
  assert.ok(csv.endsWith('\r\n'));
  const back = readCsv(csv);
  assert.deepEqual(back, [['a', 'b', 'c'], ['plain', 'with, comma', 'say "hi"'], ['two\nlines', ' padded ', 'cr\r\nlf'], ['12.5', 'true', '']]);
});

test('CSV keeps the given column order, fills missing values with empty fields and appends unknown keys', () => {
  const csv = toCsv([{ z: 1, a: 2 }, { a: 3, extra: 'x', another: [1, 2] }], ['a', 'z']);
  const back = readCsv(csv);
  assert.deepEqual(back[0], ['a', 'z', 'another', 'extra']);
  assert.deepEqual(back[1], ['2', '1', '', '']);
  assert.deepEqual(back[2], ['3', '', '[1,2]', 'x']);
});

test('CSV of no rows is the header alone', () => {
  assert.equal(toCsv([], ['a', 'b']), 'a,b\r\n');
});

test('JSON Lines: one object per line, newlines inside values escaped, types kept', () => {
  const rows = [{ a: 'x\ny', n: 3, ok: false, none: null }, { a: 'é "q"' }];
  const text = toJsonLines(rows);
  const lines = text.split('\n');
  assert.equal(lines.length, 3);
  assert.equal(lines[2], '');
  assert.deepEqual(lines.slice(0, 2).map((l) => JSON.parse(l)), rows);
  assert.equal(toJsonLines([]), '');
});
