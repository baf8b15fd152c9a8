// The study's results from its stored trials: per sequence and in total, how many test trials chose the
// keypose-based reconstruction, the exact binomial test against chance, response times, and the participants
// excluded for failing the attention check (their trials are not counted).
import { t } from '../i18n/i18n.js';
import { binomialTestTwoSided } from './binomial-test.js';

const median = (values) => {
  if (!values.length) return null;
  const s = [...values].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};

function summarize(rows, label) {
  const n = rows.length;
  const keypose = rows.filter((r) => r.chose_keypose === true).length;
  const rts = rows.map((r) => r.rt).filter((rt) => Number.isFinite(rt));
  return {
    label, n, keypose, percent: n ? (100 * keypose) / n : null,
    pValue: n ? binomialTestTwoSided(keypose, n).pValue : null,
    medianRtMs: median(rts), meanRtMs: rts.length ? rts.reduce((a, b) => a + b, 0) / rts.length : null,
  };
}

/**
 * @param {object[]} rows stored trial rows (trial-row.js) of one study
 * @returns {{sequences: object[], conditions: object[], total: object, participants: number, excluded: {participant_id, session_id, reason}[]}}
 */
export function summarizeResults(rows) {
  const sessionOf = (r) => `${r.participant_id}\u0000${r.session_id}`;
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
  const noReference = (r) => r.design === 'no-reference';
  const designed = (r, key) => (noReference(r) ? `no-reference/${key}` : key);
  const designedLabel = (r, label) => (noReference(r) ? t('study:results.noReferenceLabel', { label }) : label);
  const bySequence = new Map();
  for (const r of counted) {
    const key = designed(r, r.sequence_id);
    if (!bySequence.has(key)) bySequence.set(key, { rows: [], take: r.stimulus_take, dims: r.left_dimensions, first: r });
    bySequence.get(key).rows.push(r);
  }
  const sequences = [...bySequence.entries()]
    .sort(([a], [b]) => a.localeCompare(b, 'en', { numeric: true }))
    .map(([id, s]) => ({ id, ...summarize(s.rows, designedLabel(s.first, t('study:results.sequenceLabel', { take: s.take, dims: s.dims }))) }));
  // Pooled over performers: one condition per approach × dimensions (the factors the study varies).
  const byCondition = new Map();
  for (const r of counted) {
    const dims = r.dimensions ?? r.left_dimensions;
    const key = designed(r, `${r.approach}/${dims}`);
    if (!byCondition.has(key)) byCondition.set(key, { id: key, design: noReference(r) ? 'no-reference' : 'reference', approach: Number(r.approach), dimensions: Number(dims), rows: [], first: r });
    byCondition.get(key).rows.push(r);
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
