// The list of task segments of every performer: who, which cycle, which task, when, and whether recognition
// got its task and person right. A click (or Enter) on a row picks it as the probe.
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

// The role column: 'model' in the page's language; F_k is the method's symbol.
const roleText = (/** @type {string} */ role) => (role === 'train' ? t('style:role.train') : role === 'validation' ? 'F_k' : '');

/** @param {{correct: boolean | null, predicted: string | null, truth: string | null} | undefined} result */
function mark(result) {
  if (!result || result.correct === null) return el('td', 'style-mark', '');
  const right = result.correct;
  const td = el('td', `style-mark ${right ? 'right' : 'wrong'}`, right ? '✓' : '✗');
  const predicted = result.predicted ?? t('style:confusion.new');
  td.title = right ? t('style:mark.right', { predicted }) : t('style:mark.wrong', { predicted, truth: result.truth });
  return td;
}

/**
 * @param {HTMLTableSectionElement} body
 * @param {import('../core/boundary').RecognizeStyleResult} result
 * @param {(take: number) => {name: string, fps: number} | null} takeOf the state's take of result.segments[i].take
 * @param {(segment: number) => void} onPick
 */
export function renderSegmentRows(body, result, takeOf, onPick) {
  const rows = result.segments.map((s, i) => {
    const take = takeOf(s.take);
    const tr = el('tr');
    tr.dataset.segment = String(i);
    tr.dataset.role = s.role;
    tr.tabIndex = 0;
    const fps = take?.fps ?? 1;
    const span = `${(s.startFrame / fps).toFixed(2)}–${(s.endFrame / fps).toFixed(2)} s`;
    const role = el('td', 'style-role', roleText(s.role));
    if (s.role === 'train') role.title = t('style:role.trainTitle');
    if (s.role === 'validation') role.title = t('style:role.validationTitle');
    const performer = el('td', 'style-performer', take?.name ?? t('style:takeNumber', { number: s.take + 1 }));
    performer.translate = !take;  // a performer's name
    const task = el('td', '', s.task);
    task.translate = false;  // the task's code
    tr.append(performer, el('td', 'num', String(s.cycle + 1)),
      task, el('td', 'num', span), role,
      mark(result.task.results[i]), mark(result.person.results[i]));
    tr.addEventListener('click', () => onPick(i));
    tr.addEventListener('keydown', (event) => {
      if (event.key === 'Enter' || event.key === ' ') {
        event.preventDefault();
        onPick(i);
      }
    });
    return tr;
  });
  body.replaceChildren(...rows);
}

/**
 * Highlights the picked row and scrolls it into view.
 * @param {HTMLTableSectionElement} body
 * @param {number} segment
 */
export function markPicked(body, segment) {
  for (const row of body.querySelectorAll('tr[aria-selected="true"]')) row.removeAttribute('aria-selected');
  const row = body.querySelector(`tr[data-segment="${segment}"]`);
  if (!row) return;
  row.setAttribute('aria-selected', 'true');
  row.scrollIntoView({ block: 'nearest' });
}
