// The owner's view of a study's results: per sequence and in total, how often the keypose-based motion was
// chosen, the exact two-sided binomial test against chance, response times, and who was excluded.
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

const seconds = (ms) => (ms === null ? '–' : `${(ms / 1000).toFixed(1)} s`);

/** Fills `container` with the results of `rows` (stored trial rows of one study). */
export function renderResults(container, rows) {
  const summary = summarizeResults(rows);
  container.replaceChildren();
  container.append(el('p', `${summary.participants} participant${summary.participants === 1 ? '' : 's'} counted · ${rows.length} stored rows`, 'muted'));
  const table = el('table', undefined, 'results-table');
  const head = el('tr');
  for (const h of ['Sequence', 'Chose keypose-based', '%', 'Binomial test (vs 50 %)', 'Median RT', 'Mean RT']) head.append(el('th', h));
  table.append(el('thead'));
  table.tHead.append(head);
  const body = el('tbody');
  for (const s of [...summary.sequences, summary.total]) {
    const tr = el('tr', undefined, s === summary.total ? 'results-total' : '');
    tr.dataset.sequence = s === summary.total ? 'total' : s.id;
    tr.append(el('td', s.label), el('td', `${s.keypose} / ${s.n}`), el('td', s.percent === null ? '–' : `${Math.round(s.percent)} %`),
      el('td', formatPValue(s.pValue)), el('td', seconds(s.medianRtMs)), el('td', seconds(s.meanRtMs)));
    body.append(tr);
  }
  table.append(body);
  container.append(table);
  container.append(el('h3', 'Excluded (failed the attention check)'));
  if (!summary.excluded.length) container.append(el('p', 'None.', 'muted'));
  else {
    const list = el('ul', undefined, 'excluded-list');
    for (const x of summary.excluded) list.append(el('li', `${x.participant_id} (session ${x.session_id}): ${x.reason}`));
    container.append(list);
  }
  return summary;
}
