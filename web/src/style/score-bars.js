// One recognition's scores as horizontal bars: per label the weighted share of markers that chose it (eq. 4.3),
// the predicted label highlighted, the truth marked, and with alien recognition the labels whose trained range
// admits the probe.
import { t } from '../i18n/i18n.js';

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
 * @param {HTMLElement} list the container (emptied)
 * @param {string[]} labels
 * @param {{scores: Float64Array, predicted: string|null, truth: string|null, accepted?: string[]}} result
 */
export function renderScoreBars(list, labels, result) {
  const best = Math.max(1e-9, ...result.scores);
  const rows = labels.map((label, k) => {
    const score = result.scores[k];
    const row = el('div', 'style-bar');
    row.dataset.label = label;
    if (label === result.predicted) row.classList.add('predicted');
    if (label === result.truth) row.classList.add('truth');
    if (result.accepted?.includes(label)) row.classList.add('accepted');
    const name = el('span', 'style-bar-label', label);
    name.title = label;
    name.translate = false;  // a task code or a performer's name
    const track = el('span', 'style-bar-track');
    const fill = el('span', 'style-bar-fill');
    fill.style.width = `${(100 * score) / best}%`;
    track.append(fill);
    const value = el('span', 'style-bar-value', `${(100 * score).toFixed(0)} %`);
    row.append(name, track, value);
    row.title = t('style:bar.title', { label, share: (100 * score).toFixed(1) }) +
      (label === result.truth ? t('style:bar.truth') : '') + (result.accepted?.includes(label) ? t('style:bar.accepted') : '');
    return row;
  });
  list.replaceChildren(...rows);
}
