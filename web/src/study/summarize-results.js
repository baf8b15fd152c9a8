// The study's results from its stored trials: per sequence and in total, how many test trials chose the
// keypose-based reconstruction, the exact binomial test against chance, response times, and the participants
// excluded for failing the attention check (their trials are not counted).
import { t } from '../i18n/i18n.js';
import { binomialTestTwoSided } from './binomial-test.js';

/** @typedef {import('./study-shapes').TrialRow} TrialRow */
/**
 * @typedef {{label: string, n: number, keypose: number, percent: number|null, pValue: number|null,
 *   medianRtMs: number|null, meanRtMs: number|null}} Summary
 */

/** @param {number[]} values */
const median = (values) => {
  if (!values.length) return null;
  const s = [...values].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

/**
 * @param {TrialRow[]} rows
 * @param {string} label
 * @returns {Summary}
 */
function summarize(rows, label) {
  const n = rows.length;
  const keypose = rows.filter((r) => r.chose_keypose === true).length;
  const rts = /** @type {number[]} */ (rows.map((r) => r.rt).filter((rt) => Number.isFinite(rt)));
  return {
    label, n, keypose, percent: n ? (100 * keypose) / n : null,
    pValue: n ? binomialTestTwoSided(keypose, n).pValue : null,
    medianRtMs: median(rts), meanRtMs: rts.length ? rts.reduce((a, b) => a + b, 0) / rts.length : null,
  };
}

/**
 * @param {TrialRow[]} rows stored trial rows (trial-row.js) of one study
 * @returns {{sequences: ({id: string} & Summary)[], conditions: ({id: string, design: string, approach: number, dimensions: number} & Summary)[],
 *   total: Summary, participants: number, excluded: {participant_id?: string, session_id?: string, reason: string}[]}}
 */
export function summarizeResults(rows) {
  /** @param {TrialRow} r */
  const sessionOf = (r) => `${r.participant_id}\u0000${r.session_id}`;
  /** @type {Map<string, {participant_id?: string, session_id?: string, reason: string}>} */
  const failed = new Map();
  for (const r of rows) {
    if (r.trial_kind === 'attention' && r.attention_passed === false) {
      failed.set(sessionOf(r), { participant_id: r.participant_id, session_id: r.session_id,
        reason: t('study:results.failedCheck', { method: t(`study:methods.${r.chosen_method}`) }) });
    }
  }
  const counted = rows.filter((r) => r.trial_kind === 'test' && r.response_side && !failed.has(sessionOf(r)));
  // Rows of the no-reference design are told apart from the reference design's (rows without a design are older
  // studies', all of the reference design).
  /** @param {TrialRow} r */
  const noReference = (r) => r.design === 'no-reference';
  /** @type {(r: TrialRow, key: string) => string} */
  const designed = (r, key) => (noReference(r) ? `no-reference/${key}` : key);
  /** @type {(r: TrialRow, label: string) => string} */
  const designedLabel = (r, label) => (noReference(r) ? t('study:results.noReferenceLabel', { label }) : label);
  /** @type {Map<string, {rows: TrialRow[], take: TrialRow['stimulus_take'], dims: TrialRow['left_dimensions'], first: TrialRow}>} */
  const bySequence = new Map();
  for (const r of counted) {
    const key = designed(r, /** @type {string} */ (r.sequence_id));
    if (!bySequence.has(key)) bySequence.set(key, { rows: [], take: r.stimulus_take, dims: r.left_dimensions, first: r });
    bySequence.get(key)?.rows.push(r);
  }
  const sequences = [...bySequence.entries()]
    .sort(([a], [b]) => a.localeCompare(b, 'en', { numeric: true }))
    .map(([id, s]) => ({ id, ...summarize(s.rows, designedLabel(s.first, t('study:results.sequenceLabel', { take: s.take, dims: s.dims }))) }));
  // Pooled over performers: one condition per approach × dimensions (the factors the study varies).
  /** @type {Map<string, {id: string, design: string, approach: number, dimensions: number, rows: TrialRow[], first: TrialRow}>} */
  const byCondition = new Map();
  for (const r of counted) {
    const dims = r.dimensions ?? r.left_dimensions;
    const key = designed(r, `${r.approach}/${dims}`);
    if (!byCondition.has(key)) byCondition.set(key, { id: key, design: noReference(r) ? 'no-reference' : 'reference', approach: Number(r.approach), dimensions: Number(dims), rows: [], first: r });
    byCondition.get(key)?.rows.push(r);
  }
  const conditions = [...byCondition.values()]
    .sort((a, b) => Number(a.design !== 'reference') - Number(b.design !== 'reference') || a.approach - b.approach || a.dimensions - b.dimensions)
    .map((c) => ({ id: c.id, design: c.design, approach: c.approach, dimensions: c.dimensions,
      ...summarize(c.rows, designedLabel(c.first, t('study:results.conditionLabel', { approach: c.approach, dims: c.dimensions }))) }));
  return {
    sequences,
    conditions,
    total: summarize(counted, t('study:results.total')),
    participants: new Set(counted.map(sessionOf)).size,
    excluded: [...failed.values()],
  };
}
