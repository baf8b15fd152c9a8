// A confusion matrix as a table: rows the truth, columns the prediction, each cell's shade its share of the
// row, the diagonal (correct) in green and the rest in red.
import { t } from '../i18n/i18n.js';

/**
 * A label as shown: the core's 'new' category in the page's language, every other label (a name) as it is.
 * @param {string} label
 * @param {string} [shown]
 */
function labelText(label, shown = label) {
  return label === 'new' ? t('style:confusion.new') : shown;
}

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {string} [className]
 * @param {string} [text]
 * @returns {HTMLElementTagNameMap[K]}
 */
function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

/**
 * @param {HTMLTableElement} table
 * @param {{labels: string[], counts: Int32Array}} confusion row truth, column predicted
 */
export function renderConfusion(table, confusion) {
  const labels = Array.from(confusion.labels);
  const n = labels.length;
  // Long labels (performer names) would make the columns wide: columns show the number, rows number and name.
  const short = labels.map((label, k) => (label.length <= 4 ? label : String(k + 1)));
  const rowName = (/** @type {number} */ k) => (short[k] === labels[k] ? labels[k] : `${short[k]} · ${labels[k]}`);
  const head = el('thead');
  const headRow = el('tr');
  const corner = el('th', 'style-confusion-corner', t('style:confusion.corner'));
  corner.title = t('style:confusion.cornerTitle');
  headRow.append(corner, ...labels.map((label, k) => {
    const th = el('th', 'style-confusion-column', labelText(label, short[k]));
    th.scope = 'col';
    th.translate = label === 'new';  // the labels are task codes and performers' names; 'new' is ours
    th.title = t('style:confusion.recognisedAs', { label: labelText(label) });
    return th;
  }));
  head.append(headRow);
  const body = el('tbody');
  for (let r = 0; r < n; r++) {
    const row = Array.from(confusion.counts.subarray(r * n, (r + 1) * n));
    const total = row.reduce((s, v) => s + v, 0);
    if (total === 0 && labels[r] === 'new') continue;  // no unseen truth among the probes
    const tr = el('tr');
    const th = el('th', '', labelText(labels[r], rowName(r)));
    th.translate = labels[r] === 'new';
    th.title = labelText(labels[r]);
    th.scope = 'row';
    tr.append(th, ...row.map((count, c) => {
      const td = el('td', count === 0 ? 'zero' : r === c ? 'hit' : 'miss', String(count));
      if (count > 0) td.style.setProperty('--share', String(count / total));
      td.title = t('style:confusion.cell', { count, total, truth: labelText(labels[r]), predicted: labelText(labels[c]) });
      return td;
    }));
    body.append(tr);
  }
  table.replaceChildren(head, body);
}
