// The keypose panel: the method that makes the keyposes (the energy method, or the optimal selection with its
// K or error budget), the four thresholds of the energy method (and the distance and interval windows) as
// sliders that re-extract live, the weights, a reset to the method's values, the exports, and the performer to
// compare with.
import { DEFAULT_KEYPOSE_OPTIONS, StateEvent } from '../app-state.js';
import { SheetAlignment } from '../export/align-keyposes.js';
import { localize } from '../i18n/i18n.js';

// Each threshold by a plain name (keyposes:threshold.<name>) with the method's symbol beside it, small, for the
// researchers who know the method by its symbols (section 2.3.3); G and L mark the global and local energy.
/**
 * @typedef {'globalPrime' | 'globalHeight' | 'localPrime' | 'localHeight' | 'globalDistanceS' | 'globalIntervalS'
 *   | 'localDistanceS' | 'localIntervalS'} ThresholdName
 * @typedef {{name: ThresholdName, symbol: string, scope?: string, min: number, max: number, step: number,
 *   also?: ThresholdName}} SliderSpec
 * @typedef {import('../app-state.js').AppState} AppState
 * @typedef {(typeof SheetAlignment)[keyof typeof SheetAlignment]} Alignment
 */

/** @type {SliderSpec[]} */
const SLIDERS = [
  { name: 'globalPrime', symbol: 'Th_Pr', scope: 'G', min: 0, max: 10, step: 0.1 },
  { name: 'globalHeight', symbol: 'Diff_Ht', scope: 'G', min: 0, max: 15, step: 0.1 },
  { name: 'localPrime', symbol: 'Th_Pr', scope: 'L', min: 0, max: 10, step: 0.1 },
  { name: 'localHeight', symbol: 'Diff_Ht', scope: 'L', min: 0, max: 15, step: 0.1 },
  { name: 'globalDistanceS', symbol: 'Diff_Dt', min: 0.05, max: 0.6, step: 0.01, also: 'localDistanceS' },
  { name: 'globalIntervalS', symbol: 'Diff_In', min: 0.05, max: 1.5, step: 0.01, also: 'localIntervalS' },
];

/**
 * The method's symbol of a threshold, e.g. Th_Pr with a superscript G: the same in every language.
 * @param {SliderSpec} spec
 */
function symbolLabel(spec) {
  const symbol = document.createElement('span');
  symbol.className = 'symbol';
  symbol.translate = false;
  symbol.textContent = spec.symbol;
  if (spec.scope) symbol.append(Object.assign(document.createElement('sup'), { textContent: spec.scope }));
  return symbol;
}

const text = (/** @type {keyof HTMLElementTagNameMap} */ tag, /** @type {string} */ key) => localize(document.createElement(tag), { text: key });

/**
 * @param {SliderSpec} spec
 * @param {AppState} state
 */
function slider(spec, state) {
  const wrap = document.createElement('label');
  wrap.className = 'slider';
  localize(wrap, { title: `keyposes:threshold.${spec.name}.title` });
  const name = document.createElement('span');
  name.className = 'slider-name';
  name.append(text('span', `keyposes:threshold.${spec.name}.label`), symbolLabel(spec));
  const input = document.createElement('input');
  Object.assign(input, { type: 'range', min: spec.min, max: spec.max, step: spec.step });
  input.dataset.option = spec.name;
  const value = document.createElement('output');
  const show = () => {
    input.value = String(state.keyposeOptions[spec.name]);
    value.textContent = Number(state.keyposeOptions[spec.name]).toFixed(2);
  };
  input.addEventListener('input', () => {
    const v = Number(input.value);
    state.setKeyposeOptions(spec.also ? { [spec.name]: v, [spec.also]: v } : { [spec.name]: v });
  });
  state.on(StateEvent.KEYPOSE_OPTIONS, show);
  show();
  wrap.append(name, input, value);
  return wrap;
}

/**
 * A whole number ≥ 0 from a number field; an empty or bad field is 0 ("as many as the energy method").
 * @param {HTMLInputElement} input
 */
function countOrZero(input) {
  const v = Math.floor(Number(input.value));
  return Number.isFinite(v) && v > 0 ? v : 0;
}

/** @param {AppState} state */
function methodControls(state) {
  const wrap = document.createElement('div');
  wrap.className = 'keypose-method';
  const method = document.createElement('label');
  method.className = 'inline';
  method.append(text('span', 'keyposes:method.label'), ' ');
  const select = document.createElement('select');
  select.id = 'keypose-method-select';
  localize(select, { title: 'keyposes:method.title' });
  for (const value of ['energy', 'optimal']) select.append(localize(new Option('', value), { text: `keyposes:method.${value}` }));
  method.append(select);
  const number = (/** @type {string} */ id, /** @type {string} */ key, /** @type {string} */ step) => {
    const field = document.createElement('label');
    field.className = 'inline';
    localize(field, { title: `keyposes:method.${key}Title` });
    field.append(text('span', `keyposes:method.${key}`), ' ');
    const input = document.createElement('input');
    Object.assign(input, { type: 'number', id, min: '0', step });
    localize(input, { placeholder: 'keyposes:method.auto' });
    input.className = 'method-number';
    field.append(input);
    return { field, input };
  };
  const count = number('keypose-count', 'count', '1');
  const budget = number('keypose-budget', 'budget', '1');
  const apply = () => state.setKeyposeOptions({ method: /** @type {'energy' | 'optimal'} */ (select.value), count: countOrZero(count.input), budgetMm: Math.max(0, Number(budget.input.value) || 0) });
  select.addEventListener('change', apply);
  count.input.addEventListener('change', apply);
  budget.input.addEventListener('change', apply);
  const show = () => {
    const o = state.keyposeOptions;
    select.value = o.method === 'optimal' ? 'optimal' : 'energy';
    count.input.value = o.count > 0 ? String(o.count) : '';
    budget.input.value = o.budgetMm > 0 ? String(o.budgetMm) : '';
    count.input.disabled = budget.input.disabled = select.value !== 'optimal';
  };
  state.on(StateEvent.KEYPOSE_OPTIONS, show);
  show();
  wrap.append(method, count.field, budget.field);
  return wrap;
}

/**
 * @param {HTMLElement} element
 * @param {AppState} state
 * @param {{onExportSheet: (options?: {align?: Alignment}) => unknown, onExportCsv: () => unknown,
 *   onExportJson: () => unknown}} handlers
 */
export function mountKeyposeControls(element, state, { onExportSheet, onExportCsv, onExportJson }) {
  const sliders = document.createElement('div');
  sliders.className = 'sliders';
  sliders.append(...SLIDERS.map((s) => slider(s, state)));

  const weights = document.createElement('label');
  weights.className = 'inline';
  weights.append(text('span', 'keyposes:weights.label'), ' ');
  const select = document.createElement('select');
  select.id = 'weights-select';
  for (const value of ['uniform', 'mass']) select.append(localize(new Option('', value), { text: `keyposes:weights.${value}` }));
  select.addEventListener('change', () => state.setKeyposeOptions({ weights: /** @type {'uniform' | 'mass'} */ (select.value) }));
  state.on(StateEvent.KEYPOSE_OPTIONS, () => { select.value = state.keyposeOptions.weights; });
  select.value = state.keyposeOptions.weights;
  weights.append(select);

  const reset = button('keyposes:defaults', () => state.setKeyposeOptions({ ...DEFAULT_KEYPOSE_OPTIONS }));

  const compare = document.createElement('label');
  compare.className = 'inline';
  compare.append(text('span', 'keyposes:compare.label'), ' ');
  const compareSelect = document.createElement('select');
  compareSelect.id = 'compare-select';
  const fillCompare = () => {
    compareSelect.replaceChildren(localize(new Option('', ''), { text: 'keyposes:compare.nobody' }), ...state.takes
      .filter((t) => t.id !== state.selectedTakeId)
      .map((t) => Object.assign(new Option(t.name, String(t.id)), { translate: false })));
    compareSelect.value = state.compareTakeId !== null && state.compareTakeId !== state.selectedTakeId ? String(state.compareTakeId) : '';
  };
  compareSelect.addEventListener('change', () => state.setCompare(compareSelect.value === '' ? null : Number(compareSelect.value)));
  state.on(StateEvent.TAKES, fillCompare);
  state.on(StateEvent.SELECTION, fillCompare);
  state.on(StateEvent.TAKE_NAMES, fillCompare);
  compare.append(compareSelect);
  // How the compared sheet lines the two up: each by its own bars and counts, or by time.
  const align = document.createElement('label');
  align.className = 'inline';
  align.append(text('span', 'counts:alignLabel'), ' ');
  const alignSelect = localize(document.createElement('select'), { title: 'counts:alignTitle' });
  alignSelect.id = 'compare-align';
  for (const value of [SheetAlignment.COUNT, SheetAlignment.TIME]) {
    alignSelect.append(localize(new Option('', value), { text: `counts:align${value === SheetAlignment.COUNT ? 'Count' : 'Time'}` }));
  }
  align.append(alignSelect);
  const showAlign = () => { align.hidden = state.compareTakeId === null || state.compareTakeId === state.selectedTakeId; };
  state.on(StateEvent.COMPARE, showAlign);
  state.on(StateEvent.SELECTION, showAlign);
  showAlign();

  const exports = document.createElement('div');
  exports.className = 'button-row';
  exports.append(
    button('keyposes:export.sheet', () => onExportSheet({ align: /** @type {Alignment} */ (alignSelect.value) }), 'export-sheet'),
    button('keyposes:export.csv', onExportCsv, 'export-csv'),
    button('keyposes:export.json', onExportJson, 'export-json'),
  );
  const enableExports = () => {
    const ready = !!state.selectedKeyposes;
    for (const b of exports.querySelectorAll('button')) b.disabled = !ready;
  };
  state.on(StateEvent.KEYPOSES, enableExports);
  state.on(StateEvent.SELECTION, enableExports);
  enableExports();

  element.replaceChildren(methodControls(state), sliders, weights, reset, compare, align, exports);
}

/**
 * A button whose text is `key` and whose title is `key`Title.
 * @param {string} key
 * @param {() => unknown} onClick
 * @param {string} [id]
 */
function button(key, onClick, id) {
  const b = document.createElement('button');
  b.type = 'button';
  localize(b, { text: key, title: `${key}Title` });
  if (id) b.id = id;
  b.addEventListener('click', onClick);
  return b;
}
