// The keypose panel: the four thresholds of the method (and the distance and interval windows) as sliders that
// re-extract live, the weights, a reset to the method's values, the exports, and the performer to compare with.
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

  element.replaceChildren(sliders, weights, reset, compare, exports);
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
