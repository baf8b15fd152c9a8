// The answers a study collected elsewhere, read back for the Results tab: the files an owner downloads from
// where the rows went. Each is told by its content, not its name:
// - JSON Lines: the POST endpoint's rows (submit as data-writers.js writes them), this page's "Export JSON Lines",
//   and JATOS's results as text (each appended batch is JSON Lines, so the whole is too);
// - CSV: this page's "Export CSV" (data-writers.js, RFC 4180), read back to typed values;
// - JSON: one row (a DataPipe/OSF file, one per row, named by its row_id) or an array of rows;
// - ZIP: JATOS's results archive (.jrzip/.zip: study_result_…/comp-result_…/data.txt) or an OSF folder download;
//   every file inside is read as above.
// A row is counted once per row_id (JATOS may hold a batch twice; an OSF file and an export may overlap).
import { unzipSync } from 'fflate';
import { readCsvRecords } from './read-csv.js';

/** @typedef {import('./study-types').TrialRow} TrialRow */
/** @typedef {import('./study-types').CollectedProblem} CollectedProblem */

// Columns a CSV gives as text that the rows carry as booleans or numbers (trial-row.js, plan-trials.js).
const BOOLEAN_COLUMNS = new Set(['is_practice', 'is_attention_check', 'chose_keypose', 'attention_passed', 'kiosk', 'consented']);
const NUMBER_COLUMNS = new Set(['seed', 'participant_seed', 'trial_index', 'trial_number', 'time_elapsed', 'rt', 'stimulus_take_index',
  'approach', 'repetition', 'left_dimensions', 'right_dimensions', 'plays_watched', 'replays', 'dimensions', 'response']);

/** A CSV cell as the row had it before it was written: '' is null, known columns typed. */
/** @param {string} column @param {string} text */
function typedCell(column, text) {
  if (text === '') return null;
  if (BOOLEAN_COLUMNS.has(column) && (text === 'true' || text === 'false')) return text === 'true';
  if (NUMBER_COLUMNS.has(column) && Number.isFinite(Number(text))) return Number(text);
  return text;
}

/** @param {any} value */
const isRow = (value) => value !== null && typeof value === 'object' && !Array.isArray(value) && ('trial_kind' in value || 'trial_type' in value);

const ZIP_MAGIC = [0x50, 0x4b, 0x03, 0x04];
/** @param {Uint8Array} bytes */
const isZip = (bytes) => ZIP_MAGIC.every((b, i) => bytes[i] === b);

/**
 * The rows of one text file and its format ('jsonl', 'json', 'csv'), or a problem with where it is.
 * @param {string} text
 * @returns {{format: string, rows: TrialRow[], problems: CollectedProblem[]}}
 */
export function readCollectedText(text) {
  const body = text.replace(/^\uFEFF/, '');
  const trimmed = body.trim();
  if (!trimmed) return { format: 'empty', rows: [], problems: [] };
  if (trimmed.startsWith('{') || trimmed.startsWith('[')) {
    try {
      const value = JSON.parse(trimmed);
      return { format: 'json', rows: (Array.isArray(value) ? value : [value]).filter(isRow), problems: [] };
    } catch {
      // not one JSON value: JSON Lines, read line by line below
    }
    /** @type {TrialRow[]} */
    const rows = [];
    /** @type {CollectedProblem[]} */
    const problems = [];
    body.split(/\r?\n/).forEach((line, i) => {
      if (!line.trim()) return;
      try {
        const value = JSON.parse(line);
        rows.push(...(Array.isArray(value) ? value : [value]).filter(isRow));
      } catch (error) {
        problems.push({ line: i + 1, what: 'notJson', detail: /** @type {Error} */ (error).message });  // JSON.parse throws SyntaxError
      }
    });
    return { format: 'jsonl', rows, problems };
  }
  const [header, ...records] = readCsvRecords(body);
  if (!header || !header.includes('trial_type')) return { format: 'csv', rows: [], problems: [] };
  const rows = records.filter((r) => r.some((cell) => cell !== ''))
    .map((r) => Object.fromEntries(header.map((column, i) => [column, typedCell(column, r[i] ?? '')])));
  return { format: 'csv', rows, problems: [] };
}

/**
 * @param {{name: string, bytes: Uint8Array}[]} files as the owner picked them
 * @returns {{rows: TrialRow[], files: {name: string, format: string, rows: number}[], problems: {file: string,
 *   line?: number, what: string, detail?: string}[], duplicates: number}} rows: each row_id once, in file order;
 *   files: every file read (a zip's entries by their path inside it); problems: what could not be read, and where
 */
export function readCollectedFiles(files) {
  /** @type {{name: string, format: string, rows: number}[]} */
  const read = [];
  /** @type {(CollectedProblem & {file: string})[]} */
  const problems = [];
  /** @type {TrialRow[]} */
  const all = [];
  /** @param {string} name @param {Uint8Array} bytes */
  const readOne = (name, bytes) => {
    if (isZip(bytes)) {
      let entries;
      try {
        entries = unzipSync(bytes);
      } catch (error) {
        problems.push({ file: name, what: 'notZip', detail: error instanceof Error ? error.message : String(error) });
        return;
      }
      for (const [path, inner] of Object.entries(entries)) {
        // Folders and the archivers' own files (macOS resource forks) hold no answers.
        if (path.endsWith('/') || path.startsWith('__MACOSX/') || /(^|\/)\.[^/]*$/.test(path)) continue;
        readOne(`${name}: ${path}`, inner);
      }
      return;
    }
    let text;
    try {
      text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
    } catch {
      problems.push({ file: name, what: 'notText' });
      return;
    }
    const result = readCollectedText(text);
    problems.push(...result.problems.map((p) => ({ file: name, ...p })));
    if (result.format !== 'empty' && !result.rows.length && !result.problems.length) problems.push({ file: name, what: 'noRows' });
    if (result.rows.length) read.push({ name, format: result.format, rows: result.rows.length });
    all.push(...result.rows);
  };
  for (const file of files) readOne(file.name, file.bytes);
  const seen = new Set();
  const rows = all.filter((r) => !r.row_id || (!seen.has(r.row_id) && seen.add(r.row_id)));
  return { rows, files: read, problems, duplicates: all.length - rows.length };
}

/**
 * What a set of rows holds, for saying which answers are counted.
 * @param {TrialRow[]} rows
 * @returns {{participants: number, sessions: number, trials: number, studies: string[]}} trials: the A/B trials
 */
export function describeRows(rows) {
  return {
    participants: new Set(rows.map((r) => r.participant_id).filter(Boolean)).size,
    sessions: new Set(rows.map((r) => `${r.participant_id}\u0000${r.session_id}`)).size,
    trials: rows.filter((r) => r.trial_type === 'ab-motion').length,
    studies: [...new Set(rows.map((r) => r.study_id).filter(Boolean))].sort(),
  };
}
