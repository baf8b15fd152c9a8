// The owner's view of a study's results: per sequence and in total, how often the keypose-based motion was
// chosen, the exact two-sided binomial test against chance, response times, and who was excluded.
import { t } from '../i18n/i18n.js';
import { conditionPlot } from './condition-plot.js';
import { summarizeResults } from './summarize-results.js';

const el = (tag, text, className) => {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  if (className) e.className = className;
  return e;
};

export function formatPValue(p) {
  if (p === null) return '–';
  if (p < 1e-4) return `p = ${p.toExponential(1)}`;
  return `p = ${p < 0.001 ? p.toFixed(4) : p.toFixed(3)}`;
}

const seconds = (ms) => (ms === null ? '–' : t('study:results.seconds', { s: (ms / 1000).toFixed(1) }));

function resultsTable(first, groups, total, key) {
  const table = el('table', undefined, 'results-table');
  const head = el('tr');
  for (const h of [first, t('study:results.choseKeypose'), '%', t('study:results.binomial'), t('study:results.medianRt'), t('study:results.meanRt')]) head.append(el('th', h));
  table.append(el('thead'));
  table.tHead.append(head);
  const body = el('tbody');
  for (const s of [...groups, total]) {
    const tr = el('tr', undefined, s === total ? 'results-total' : '');
    tr.dataset[key] = s === total ? 'total' : s.id;
    tr.append(el('td', s.label), el('td', `${s.keypose} / ${s.n}`), el('td', s.percent === null ? '–' : `${Math.round(s.percent)} %`),
      el('td', formatPValue(s.pValue)), el('td', seconds(s.medianRtMs)), el('td', seconds(s.meanRtMs)));
    body.append(tr);
  }
  table.append(body);
  return table;
}

/** The per-condition table as exported: one row per approach × dimensions, then the total. */
export function conditionRows(summary) {
  return [...summary.conditions, { ...summary.total, id: 'total', approach: '', dimensions: '' }].map((c) => ({
    condition: c.id, approach: c.approach, dimensions: c.dimensions, chose_keypose: c.keypose, n: c.n,
    percent: c.percent === null ? '' : c.percent.toFixed(1), p_value_two_sided: c.pValue ?? '',
    median_rt_ms: c.medianRtMs ?? '', mean_rt_ms: c.meanRtMs === null ? '' : Math.round(c.meanRtMs),
  }));
}

export const CONDITION_COLUMNS = Object.freeze(['condition', 'approach', 'dimensions', 'chose_keypose', 'n', 'percent', 'p_value_two_sided', 'median_rt_ms', 'mean_rt_ms']);

/** Fills `container` with the results of `rows` (stored trial rows of one study). */
export function renderResults(container, rows) {
  const summary = summarizeResults(rows);
  container.replaceChildren();
  container.append(el('p', t('study:results.counted', { participants: summary.participants, rows: rows.length }), 'muted'));
  container.append(el('h3', t('study:results.perCondition')));
  container.append(conditionPlot(summary.conditions));
  container.append(resultsTable(t('study:results.condition'), summary.conditions, summary.total, 'condition'));
  container.append(el('h3', t('study:results.perSequence')));
  container.append(resultsTable(t('study:results.sequence'), summary.sequences, summary.total, 'sequence'));
  container.append(el('h3', t('study:results.excluded')));
  if (!summary.excluded.length) container.append(el('p', t('study:results.none'), 'muted'));
  else {
    const list = el('ul', undefined, 'excluded-list');
    for (const x of summary.excluded) list.append(el('li', t('study:results.excludedWho', { participant: x.participant_id, session: x.session_id, reason: x.reason })));
    container.append(list);
  }
  return summary;
}
