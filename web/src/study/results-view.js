// The owner's view of a study's results: which answers are counted (this browser's, or the collected files
// loaded), then per condition and per sequence how often the keypose-based motion was chosen, the exact two-sided
// binomial test against chance, response times, and who was excluded.
import { t } from '../i18n/i18n.js';
import { describeRows } from './collected-files.js';
import { conditionPlot } from './condition-plot.js';
import { summarizeResults } from './summarize-results.js';

/** @typedef {import('./study-types').ResultGroup} ResultGroup */
/** @typedef {import('./study-types').ResultsSummary} ResultsSummary */
/** @typedef {import('./study-types').TrialRow} TrialRow */

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {string} [text]
 * @param {string} [className]
 * @returns {HTMLElementTagNameMap[K]}
 */
const el = (tag, text, className) => {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  if (className) e.className = className;
  return e;
};

/** @param {number|null} p */
export function formatPValue(p) {
  if (p === null) return '–';
  if (p < 1e-4) return `p = ${p.toExponential(1)}`;
  return `p = ${p < 0.001 ? p.toFixed(4) : p.toFixed(3)}`;
}

/** @param {number|null} ms */
const seconds = (ms) => (ms === null ? '–' : t('study:results.seconds', { s: (ms / 1000).toFixed(1) }));

/**
 * @param {string} first the first column's heading
 * @param {ResultGroup[]} groups
 * @param {ResultGroup} total
 * @param {string} key the rows' data- attribute
 */
function resultsTable(first, groups, total, key) {
  const table = el('table', undefined, 'results-table');
  const head = el('tr');
  for (const h of [first, t('study:results.choseKeypose'), '%', t('study:results.binomial'), t('study:results.medianRt'), t('study:results.meanRt')]) head.append(el('th', h));
  table.append(el('thead'));
  /** @type {HTMLTableSectionElement} */ (table.tHead).append(head);  // appended just above
  const body = el('tbody');
  for (const s of [...groups, total]) {
    const tr = el('tr', undefined, s === total ? 'results-total' : '');
    tr.dataset[key] = s === total ? 'total' : s.id;
    const label = el('td', s.label);
    // A sequence is named by its take as the rows recorded it (the owner's word, the same in every language).
    if (key === 'sequence' && s !== total) label.translate = false;
    tr.append(label, el('td', `${s.keypose} / ${s.n}`), el('td', s.percent === null ? '–' : `${Math.round(s.percent)} %`),
      el('td', formatPValue(s.pValue)), el('td', seconds(s.medianRtMs)), el('td', seconds(s.meanRtMs)));
    body.append(tr);
  }
  table.append(body);
  return table;
}

/**
 * The per-condition table as exported: one row per approach × dimensions, then the total.
 * @param {ResultsSummary} summary
 */
export function conditionRows(summary) {
  return [...summary.conditions, { ...summary.total, id: 'total', approach: '', dimensions: '' }].map((c) => ({
    condition: c.id, approach: c.approach, dimensions: c.dimensions, chose_keypose: c.keypose, n: c.n,
    percent: c.percent === null ? '' : c.percent.toFixed(1), p_value_two_sided: c.pValue ?? '',
    median_rt_ms: c.medianRtMs ?? '', mean_rt_ms: c.meanRtMs === null ? '' : Math.round(c.meanRtMs), design: c.design ?? '',
  }));
}

// design last: the columns before it are those of older exports.
export const CONDITION_COLUMNS = Object.freeze(['condition', 'approach', 'dimensions', 'chose_keypose', 'n', 'percent', 'p_value_two_sided', 'median_rt_ms', 'mean_rt_ms', 'design']);

/**
 * One sentence on the rows counted: participants, A/B trials, rows (each number in its plural).
 * @param {TrialRow[]} rows
 */
function countsText(rows) {
  const d = describeRows(rows);
  return t('study:results.counts', { participants: t('study:results.participantsN', { count: d.participants }),
    trials: t('study:results.trialsN', { count: d.trials }), rows: t('study:results.rowsN', { count: rows.length }) });
}

/**
 * What the problem with a loaded file is, in the page's language.
 * @param {import('./study-types').CollectedProblem} p
 */
export function problemText(p) {
  return t(`study:results.problem.${p.what}`, { file: p.file, line: p.line });
}

/**
 * Which answers are counted: only this browser's (said plainly), or the loaded files, each with its rows, and
 * what in them could not be read.
 * @param {TrialRow[]} rows
 * @param {{kind: 'local'} | {kind: 'files', files: {name: string, format: string, rows: number}[], problems: import('./study-types').CollectedProblem[], duplicates: number}} counting
 */
function countingBlock(rows, counting) {
  const block = el('div', undefined, 'results-counting');
  block.dataset.counting = counting.kind;
  if (counting.kind === 'local') {
    block.append(el('p', t('study:results.localOnly', { counts: countsText(rows) }), 'results-counted'));
    return block;
  }
  block.append(el('p', t('study:results.fromFiles', { counts: countsText(rows), files: t('study:results.filesN', { count: counting.files.length }) }), 'results-counted'));
  const list = el('ul', undefined, 'results-files');
  for (const f of counting.files) {
    const item = el('li');
    const name = el('span', f.name);
    name.translate = false;  // the owner's file name
    item.append(name, ` — ${t('study:results.fileRows', { rows: t('study:results.rowsN', { count: f.rows }), format: t(`study:results.formats.${f.format}`) })}`);
    list.append(item);
  }
  block.append(list);
  const studies = describeRows(rows).studies;
  if (studies.length) block.append(el('p', t('study:results.studies', { ids: studies.join(', ') }), 'muted'));
  if (counting.duplicates) block.append(el('p', t('study:results.duplicates', { count: counting.duplicates }), 'muted'));
  if (counting.problems.length) block.append(el('pre', counting.problems.map(problemText).join('\n'), 'results-problems'));
  return block;
}

/**
 * Fills `container` with the results of `rows` (trial rows of one study, each row_id once).
 * @param {HTMLElement} container
 * @param {TrialRow[]} rows
 * @param {Parameters<typeof countingBlock>[1]} [counting] where the rows come from (default: this browser)
 */
export function renderResults(container, rows, counting = { kind: 'local' }) {
  const summary = /** @type {ResultsSummary} */ (summarizeResults(rows));
  container.replaceChildren();
  container.append(countingBlock(rows, counting));
  container.append(el('p', t('study:results.counted', { participants: summary.participants, n: summary.total.n }), 'muted'));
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
