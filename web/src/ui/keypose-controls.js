// The keypose panel: the method that makes the keyposes (the energy method, or the optimal selection with its
// K or error budget), the four thresholds of the energy method (and the distance and interval windows) as
// sliders that re-extract live, the weights, a reset to the method's values, the exports, and the performer to
// compare with.
import { DEFAULT_KEYPOSE_OPTIONS, StateEvent } from '../app-state.js';

const SLIDERS = [
  { name: 'globalPrime', label: 'Th_Pr global', title: 'Prime threshold on the global energy: a minimum at or below it is a candidate', min: 0, max: 10, step: 0.1 },
  { name: 'globalHeight', label: 'Diff_Ht global', title: 'Height threshold on the global energy: else its rise to the neighbouring maxima must reach this', min: 0, max: 15, step: 0.1 },
  { name: 'localPrime', label: 'Th_Pr local', title: 'Prime threshold on the body-centred energy', min: 0, max: 10, step: 0.1 },
  { name: 'localHeight', label: 'Diff_Ht local', title: 'Height threshold on the body-centred energy', min: 0, max: 15, step: 0.1 },
  { name: 'globalDistanceS', label: 'Diff_Dt (s)', title: 'How far from a beat a minimum may lie', min: 0.05, max: 0.6, step: 0.01, also: 'localDistanceS' },
  { name: 'globalIntervalS', label: 'Diff_In (s)', title: 'The least time between consecutive candidates', min: 0.05, max: 1.5, step: 0.01, also: 'localIntervalS' },
];

function slider(spec, state) {
  const wrap = document.createElement('label');
  wrap.className = 'slider';
  wrap.title = spec.title;
  const name = document.createElement('span');
  name.textContent = spec.label;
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

/** A whole number ≥ 0 from a number field; an empty or bad field is 0 ("as many as the energy method"). */
function countOrZero(input) {
  const v = Math.floor(Number(input.value));
  return Number.isFinite(v) && v > 0 ? v : 0;
}

function methodControls(state) {
  const wrap = document.createElement('div');
  wrap.className = 'keypose-method';
  const method = document.createElement('label');
  method.className = 'inline';
  method.textContent = 'Keyposes by ';
  const select = document.createElement('select');
  select.id = 'keypose-method-select';
  select.title = 'Energy: the method\'s stops near the beats. Optimal: the near-beat poses that rebuild the motion best by interpolation';
  for (const [value, text] of [['energy', 'energy (the method)'], ['optimal', 'optimal rebuild']]) select.append(new Option(text, value));
  method.append(select);
  const number = (id, label, title, step) => {
    const field = document.createElement('label');
    field.className = 'inline';
    field.title = title;
    field.textContent = label;
    const input = document.createElement('input');
    Object.assign(input, { type: 'number', id, min: '0', step, placeholder: 'auto' });
    input.className = 'method-number';
    field.append(input);
    return { field, input };
  };
  const count = number('keypose-count', 'K ', 'How many keyposes the optimal selection picks (empty: as many as the energy method finds)', '1');
  const budget = number('keypose-budget', 'or ≤ mm ', 'With no K: the fewest keyposes whose rebuild stays within this RMS error per marker', '1');
  const apply = () => state.setKeyposeOptions({ method: select.value, count: countOrZero(count.input), budgetMm: Math.max(0, Number(budget.input.value) || 0) });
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

export function mountKeyposeControls(element, state, { onExportSheet, onExportCsv, onExportJson }) {
  const sliders = document.createElement('div');
  sliders.className = 'sliders';
  sliders.append(...SLIDERS.map((s) => slider(s, state)));

  const weights = document.createElement('label');
  weights.className = 'inline';
  weights.textContent = 'Weights ';
  const select = document.createElement('select');
  select.id = 'weights-select';
  for (const [value, text] of [['uniform', 'all 1 (the method)'], ['mass', 'mass distribution']]) select.append(new Option(text, value));
  select.addEventListener('change', () => state.setKeyposeOptions({ weights: select.value }));
  state.on(StateEvent.KEYPOSE_OPTIONS, () => { select.value = state.keyposeOptions.weights; });
  select.value = state.keyposeOptions.weights;
  weights.append(select);

  const reset = button('Method defaults', 'Back to the method\'s thresholds', () => state.setKeyposeOptions({ ...DEFAULT_KEYPOSE_OPTIONS }));

  const compare = document.createElement('label');
  compare.className = 'inline';
  compare.textContent = 'Compare with ';
  const compareSelect = document.createElement('select');
  compareSelect.id = 'compare-select';
  const fillCompare = () => {
    compareSelect.replaceChildren(new Option('nobody', ''), ...state.takes
      .filter((t) => t.id !== state.selectedTakeId)
      .map((t) => new Option(t.name, String(t.id))));
    compareSelect.value = state.compareTakeId !== null && state.compareTakeId !== state.selectedTakeId ? String(state.compareTakeId) : '';
  };
  compareSelect.addEventListener('change', () => state.setCompare(compareSelect.value === '' ? null : Number(compareSelect.value)));
  state.on(StateEvent.TAKES, fillCompare);
  state.on(StateEvent.SELECTION, fillCompare);
  compare.append(compareSelect);

  const exports = document.createElement('div');
  exports.className = 'button-row';
  exports.append(
    button('Sheet (PNG)', 'A printable sheet of the selected performer\'s keyposes', onExportSheet, 'export-sheet'),
    button('CSV', 'The keyposes as a table', onExportCsv, 'export-csv'),
    button('JSON', 'The keyposes with their beats and thresholds', onExportJson, 'export-json'),
  );
  const enableExports = () => {
    const ready = !!state.selectedKeyposes;
    for (const b of exports.querySelectorAll('button')) b.disabled = !ready;
  };
  state.on(StateEvent.KEYPOSES, enableExports);
  state.on(StateEvent.SELECTION, enableExports);
  enableExports();

  element.replaceChildren(methodControls(state), sliders, weights, reset, compare, exports);
}

function button(text, title, onClick, id) {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  b.title = title;
  if (id) b.id = id;
  b.addEventListener('click', onClick);
  return b;
}
