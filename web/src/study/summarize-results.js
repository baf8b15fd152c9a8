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
  const bySequence = new Map();
  for (const r of counted) {
    const key = r.sequence_id;
    if (!bySequence.has(key)) bySequence.set(key, { rows: [], take: r.stimulus_take, dims: r.left_dimensions });
    bySequence.get(key).rows.push(r);
  }
  const sequences = [...bySequence.entries()]
    .sort(([a], [b]) => a.localeCompare(b, 'en', { numeric: true }))
    .map(([id, s]) => ({ id, ...summarize(s.rows, t('study:results.sequenceLabel', { take: s.take, dims: s.dims })) }));
  // Pooled over performers: one condition per approach × dimensions (the factors the study varies).
  const byCondition = new Map();
  for (const r of counted) {
    const dims = r.dimensions ?? r.left_dimensions;
    const key = `${r.approach}/${dims}`;
    if (!byCondition.has(key)) byCondition.set(key, { approach: Number(r.approach), dimensions: Number(dims), rows: [] });
    byCondition.get(key).rows.push(r);
  }
  const conditions = [...byCondition.values()]
    .sort((a, b) => a.approach - b.approach || a.dimensions - b.dimensions)
    .map((c) => ({ id: `${c.approach}/${c.dimensions}`, approach: c.approach, dimensions: c.dimensions,
      ...summarize(c.rows, t('study:results.conditionLabel', { approach: c.approach, dims: c.dimensions })) }));
  return {
    sequences,
    conditions,
    total: summarize(counted, t('study:results.total')),
    participants: new Set(counted.map(sessionOf)).size,
    excluded: [...failed.values()],
  };
}
