// The end-effector error per dimension for one performer (dissertation Tables 3.2-3.3): the summed 3D distance
// of hands and feet between rebuilt and original poses over the cycle, keypose-based vs uniform-based. One
// column per dimension count, so that the table stays short beside the figures.
import { t } from '../i18n/i18n.js';

// Metres with one decimal: the sums run to hundreds of thousands of millimetres over a cycle.
const formatMetres = (/** @type {number} */ mm) => (mm / 1000).toFixed(1);

/**
 * @param {HTMLTableElement} table
 * @param {number[]} dims the dimension count of each column of errors
 * @param {{keypose: Float64Array, uniform: Float64Array}} errors mm per dims entry
 * @param {number} focus index of the highlighted dims entry
 */
export function renderErrorTable(table, dims, errors, focus) {
  const cell = (/** @type {'th' | 'td'} */ tag, /** @type {string} */ text, /** @type {string} */ className = '') => {
    const c = document.createElement(tag);
    c.textContent = text;
    if (className) c.className = className;
    return c;
  };
  const focused = (/** @type {number} */ i, className = '') => `${className}${i === focus ? ' focused' : ''}`.trim();
  const head = document.createElement('thead');
  const headRow = document.createElement('tr');
  headRow.append(cell('th', 'Σ m'), ...dims.map((d, i) => cell('th', `${d}D`, focused(i))));
  head.append(headRow);
  const row = (/** @type {string} */ label, /** @type {string} */ className, /** @type {HTMLElement[]} */ values) => {
    const tr = document.createElement('tr');
    tr.append(cell('th', label, className), ...values);
    return tr;
  };
  const body = document.createElement('tbody');
  body.append(
    row(t('lowdim:row.keypose'), 'keypose', dims.map((_, i) => cell('td', formatMetres(errors.keypose[i]), focused(i)))),
    row(t('lowdim:row.uniform'), 'uniform', dims.map((_, i) => cell('td', formatMetres(errors.uniform[i]), focused(i)))),
    row(t('lowdim:errors.betterBy'), '', dims.map((_, i) => {
      const u = errors.uniform[i];
      const share = u > 0 ? (u - errors.keypose[i]) / u : 0;
      return cell('td', `${share >= 0 ? '+' : '−'}${Math.abs(100 * share).toFixed(1)} %`, focused(i, share >= 0 ? 'better' : 'worse'));
    })));
  table.replaceChildren(head, body);
}
