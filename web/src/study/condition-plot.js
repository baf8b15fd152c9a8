// The owner's plot of the choice share per condition: one bar per approach × dimensions, the share of test
// trials that chose the keypose-based motion, the 50 % chance line, and each bar's n. SVG built with DOM
// calls (attributes, no inline style: the page's CSP has no 'unsafe-inline').
import { t } from '../i18n/i18n.js';

const SVG = 'http://www.w3.org/2000/svg';

/**
 * @param {string} tag
 * @param {Record<string, string|number>} [attributes]
 * @param {string} [text]
 */
const svg = (tag, attributes = {}, text) => {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
};

/**
 * @param {import('./study-types').ResultGroup[]} conditions from summarizeResults
 * @param {{width?: number, barHeight?: number}} [size]
 */
export function conditionPlot(conditions, { width = 560, barHeight = 28 } = {}) {
  const left = 170;
  const right = 110;  // room for "100 % (n 999)"
  const top = 24;
  const height = top + conditions.length * (barHeight + 10) + 24;
  const plotWidth = width - left - right;
  /** @param {number} percent */
  const x = (percent) => left + (plotWidth * percent) / 100;
  const root = svg('svg', { viewBox: `0 0 ${width} ${height}`, width, height, class: 'condition-plot', role: 'img', 'aria-label': t('study:results.plotLabel') });
  for (const tick of [0, 25, 50, 75, 100]) {
    root.append(svg('line', { x1: x(tick), x2: x(tick), y1: top - 6, y2: height - 20, class: tick === 50 ? 'plot-chance' : 'plot-grid' }));
    root.append(svg('text', { x: x(tick), y: height - 6, 'text-anchor': 'middle', class: 'plot-tick' }, `${tick} %`));
  }
  conditions.forEach((c, i) => {
    const y = top + i * (barHeight + 10);
    const bar = svg('rect', { x: left, y, width: Math.max(0, x(c.percent ?? 0) - left), height: barHeight, class: 'plot-bar' });
    bar.dataset.condition = c.id;
    bar.append(svg('title', {}, t('study:results.barTitle', { label: c.label, keypose: c.keypose, n: c.n })));
    root.append(svg('text', { x: left - 8, y: y + barHeight / 2 + 4, 'text-anchor': 'end', class: 'plot-label' }, c.label), bar,
      svg('text', { x: x(c.percent ?? 0) + 6, y: y + barHeight / 2 + 4, class: 'plot-value' }, c.percent === null ? '–' : t('study:results.barValue', { percent: Math.round(c.percent), n: c.n })));
  });
  root.append(svg('text', { x: x(50), y: 12, 'text-anchor': 'middle', class: 'plot-tick' }, t('study:results.chance')));
  return root;
}
