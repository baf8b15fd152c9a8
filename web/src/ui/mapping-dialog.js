// The body mapping of a skeleton take, shown when the mapper is not sure (or on request): each body part with
// the joint it was mapped to and how sure the mapper is, each changeable from a list of the file's joints.
// Apply re-reads the take with the fix (remembered for the rig); the fix can be exported and imported as JSON.
// The height found from the body's proportions is shown and can be typed over (a scale in the fix). With
// `assign`, a file whose markers have no usable names gets each body marker assigned one of them by hand.
import { download } from '../export/download.js';
import { t } from '../i18n/i18n.js';
import { parseMappingDocument } from '../io/mapping-store.js';

export const UNSURE_BELOW = 0.8;  // a part placed with less confidence than this makes the dialog open

/** True when a mapping has an essential part (the twelve limb joints) missing or placed without a name. */
export function mappingIsUnsure(mapping) {
  if (!mapping?.parts?.length || mapping.parts[0] !== 'left hip') return false;  // marker sets are not edited here
  return mapping.confidence.slice(0, 12).some((c) => c < UNSURE_BELOW);
}

function el(tag, props = {}, children = []) {
  const e = document.createElement(tag);
  Object.assign(e, props);
  e.append(...children);
  return e;
}

/**
 * Opens the dialog; resolves when it closes. onApply(parts, {scale}) re-reads the take with {part: label} and
 * the size the user typed (scale 0: from the proportions); exportDocument(parts, scale) → the JSON to download.
 */
export function openMappingDialog({ take, onApply, exportDocument, assign = false }) {
  const mapping = take.mapping;
  const dialog = el('dialog', { className: 'mapping-dialog' });
  dialog.setAttribute('aria-label', `Body mapping of ${take.fileName || take.name}`);
  const selects = new Map();
  const rows = mapping.parts.map((part, i) => {
    const select = el('select', { name: part });
    select.setAttribute('aria-label', part);
    select.append(el('option', { value: '', textContent: '(none)' }));
    for (const label of take.labels) select.append(el('option', { value: label, textContent: label }));
    select.value = mapping.sources[i] ?? '';
    selects.set(part, select);
    const confidence = mapping.confidence[i];
    const sure = el('td', { className: confidence < UNSURE_BELOW ? 'unsure' : 'sure', textContent: mapping.sources[i] ? `${Math.round(100 * confidence)} %` : '—' });
    return el('tr', {}, [el('th', { textContent: part, scope: 'row' }), el('td', {}, [select]), sure]);
  });
  const chosen = () => {
    const parts = {};
    mapping.parts.forEach((part, i) => {
      const value = selects.get(part).value;
      if (value && value !== mapping.sources[i]) parts[part] = value;
      else if (value && mapping.confidence[i] < 1) parts[part] = value;  // confirmed by the user
    });
    return parts;
  };
  const status = el('p', { className: 'mapping-status' });
  // The size: the height found, typed over to rescale (the factor on the current scale goes into the fix).
  const height = mapping.heightM > 0
    ? el('input', { type: 'number', name: 'height', min: '0.5', max: '2.5', step: '0.01', value: mapping.heightM.toFixed(2) })
    : null;
  height?.setAttribute('aria-label', t('rigs:heightLabel'));
  const chosenScale = () => {
    const h = Number(height?.value);
    if (!height || !Number.isFinite(h) || Math.abs(h - mapping.heightM) < 0.005) return 0;
    return (mapping.scale || 1) * h / mapping.heightM;
  };
  const heightValid = () => !height || (Number(height.value) >= 0.5 && Number(height.value) <= 2.5);
  const heightRow = height
    ? el('p', { className: 'mapping-height' }, [el('label', {}, [el('span', { textContent: `${t('rigs:heightLabel')} ` }), height]), el('small', { textContent: ` ${t('rigs:heightHint')}` })])
    : '';
  const importInput = el('input', { type: 'file', accept: '.json,application/json', hidden: true });
  importInput.addEventListener('change', async () => {
    const file = importInput.files?.[0];
    if (!file) return;
    try {
      const doc = parseMappingDocument(await file.text());
      for (const [part, label] of Object.entries(doc.parts)) if (selects.has(part)) selects.get(part).value = label;
      status.textContent = `${file.name}: ${Object.keys(doc.parts).length} parts imported; Apply to use them.`;
    } catch (error) {
      status.textContent = `${file.name}: ${error.message}`;
    }
  });
  const button = (text, onClick, className = '') => {
    const b = el('button', { type: 'button', textContent: text, className });
    b.addEventListener('click', onClick);
    return b;
  };
  const done = /** @type {Promise<void>} */ (new Promise((resolve) => dialog.addEventListener('close', () => { dialog.remove(); resolve(); })));
  dialog.append(
    assign ? el('h2', { textContent: t('rigs:assignTitle', { file: take.fileName || take.name }) }) : el('h2', { textContent: `Body mapping: ${take.fileName || take.name}` }),
    assign ? el('p', { className: 'mapping-assign-intro', textContent: t('rigs:assignIntro') }) : el('p', { textContent: `${mapping.rig || 'Rig not recognised by name'}. Parts marked in colour were placed by the skeleton's shape, not by a name: check them, fix any from the lists, then Apply. The fix is remembered for this rig.` }),
    heightRow,
    el('table', {}, [el('thead', {}, [el('tr', {}, [el('th', { textContent: 'Body part' }), el('th', { textContent: assign ? t('rigs:markerColumn') : 'Joint' }), el('th', { textContent: 'Sure' })])]), el('tbody', {}, rows)]),
    status,
    el('div', { className: 'mapping-buttons' }, [
      button('Apply', async () => {
        if (!heightValid()) {
          status.textContent = t('rigs:heightInvalid');
          return;
        }
        dialog.close();
        await onApply(chosen(), { scale: chosenScale() });
      }, 'primary'),
      button('Export JSON', () => {
        const doc = exportDocument(chosen(), chosenScale());
        download(new Blob([JSON.stringify(doc, null, 1)], { type: 'application/json' }), `${(take.name || 'rig').replace(/[^\w.-]+/g, '_')}-mapping.json`);
      }),
      button('Import JSON…', () => importInput.click()),
      button('Close', () => dialog.close()),
      importInput,
    ]),
  );
  document.body.append(dialog);
  dialog.showModal();
  return done;
}

/** Asks which of several animations to read; resolves with its index or null. */
export function chooseFromList(title, names, defaultIndex) {
  const dialog = el('dialog', { className: 'mapping-dialog' });
  dialog.setAttribute('aria-label', title);
  const select = el('select', { name: 'animation' });
  select.setAttribute('aria-label', 'Animation');
  names.forEach((n, i) => select.append(el('option', { value: String(i), textContent: n })));
  select.value = String(defaultIndex);
  let result = null;
  const ok = el('button', { type: 'button', textContent: 'Open', className: 'primary' });
  ok.addEventListener('click', () => { result = Number(select.value); dialog.close(); });
  const cancel = el('button', { type: 'button', textContent: 'Cancel' });
  cancel.addEventListener('click', () => dialog.close());
  dialog.append(el('h2', { textContent: title }), select, el('div', { className: 'mapping-buttons' }, [ok, cancel]));
  document.body.append(dialog);
  dialog.showModal();
  return new Promise((resolve) => dialog.addEventListener('close', () => { dialog.remove(); resolve(result); }));
}
