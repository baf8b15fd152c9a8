// The body mapping of a skeleton take, shown when the mapper is not sure (or on request): each body part with
// the joint it was mapped to and how sure the mapper is, each changeable from a list of the file's joints.
// Apply re-reads the take with the fix (remembered for the rig); the fix can be exported and imported as JSON.
// The height found from the body's proportions is shown and can be typed over (a scale in the fix). With
// `assign`, a file whose markers have no usable names gets each body marker assigned one of them by hand.
import { bodyModel } from '../body-model.js';
import { download } from '../export/download.js';
import { t } from '../i18n/i18n.js';
import { parseMappingDocument } from '../io/mapping-store.js';
import { errorMessage } from './error-message.js';
import { message, messageNodes, messageText, showMessage } from './message-text.js';
import { rigName } from './rig-name.js';

export const UNSURE_BELOW = 0.8;  // a part placed with less confidence than this makes the dialog open

/**
 * The mapping the dialog shows: the core's (BodyMapping), or the one load-files.js makes for markers to assign.
 * @typedef {{rig: string, parts: string[], sources: string[], confidence: ArrayLike<number>, heightM?: number,
 *   scale?: number}} DialogMapping
 */

/**
 * True when a mapping has an essential part (the twelve limb joints) missing or placed without a name, or
 * (marker sets) a marker whose label was guessed from where it is on the body rather than read from its name.
 * @param {import('../core/boundary').BodyMapping | null | undefined} mapping
 */
export function mappingIsUnsure(mapping) {
  if (!mapping?.parts?.length) return false;
  if (mapping.parts[0] !== 'left hip') return mapping.sources.some((s, /** @type {number} */ i) => s && mapping.confidence[i] < UNSURE_BELOW);
  return mapping.confidence.slice(0, 12).some((c) => c < UNSURE_BELOW);
}

const BODY_MARKERS = new Set(bodyModel.markers.map((m) => m.name));

/**
 * A body part's name in the page's language: a skeleton's joint ("left knee") or a body marker ("LFHD").
 * @param {string} part
 */
function bodyPartName(part) {
  return BODY_MARKERS.has(part) ? t(`rigs:marker.${part}`) : t(`studio:bodyPart.${part.replaceAll(' ', '_')}`, { defaultValue: part });
}

/**
 * The body marker a file's label names ("Matt:LFHD" → "LFHD"), or null.
 * @param {string} label
 */
function bodyMarkerOf(label) {
  const code = /** @type {string} */ (String(label).split(':').pop()).toUpperCase();  // split gives one part at least
  return BODY_MARKERS.has(code) ? code : null;
}

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {Partial<HTMLElementTagNameMap[K]>} [props]
 * @param {(Node | string)[]} [children]
 * @returns {HTMLElementTagNameMap[K]}
 */
function el(tag, props = {}, children = []) {
  const e = document.createElement(tag);
  Object.assign(e, props);
  e.append(...children);
  return e;
}

/**
 * Opens the dialog; resolves when it closes. onApply(parts, {scale}) re-reads the take with {part: label} and
 * the size the user typed (scale 0: from the proportions); exportDocument(parts, scale) → the JSON to download.
 * @param {{take: {name: string, fileName: string, labels: string[], mapping?: DialogMapping},
 *   onApply: (parts: Record<string, string>, size: {scale?: number}) => unknown,
 *   exportDocument: (parts: Record<string, string>, scale: number) => unknown, assign?: boolean}} options
 * @returns {Promise<void>}
 */
export function openMappingDialog({ take, onApply, exportDocument, assign = false }) {
  const mapping = /** @type {DialogMapping} */ (take.mapping);  // both callers (load-files.js) open it with one
  const heightM = mapping.heightM ?? 0;
  const dialog = el('dialog', { className: 'mapping-dialog' });
  dialog.setAttribute('aria-label', t('studio:mapping.label', { name: take.fileName || take.name }));
  /** @type {Map<string, HTMLSelectElement>} */
  const selects = new Map();
  const rows = mapping.parts.map((part, /** @type {number} */ i) => {
    const select = el('select', { name: part });
    const partName = bodyPartName(part);
    select.setAttribute('aria-label', partName);
    // A part made from several of the file's markers (a segment cluster's centre) has no one label: the empty
    // choice keeps it and says what it is made from.
    const source = mapping.sources[i] ?? '';
    const derived = source !== '' && !take.labels.includes(source);
    select.append(el('option', { value: '', textContent: derived ? source : t('studio:mapping.none'), translate: !derived }));
    // The file's labels as they are; one that names a body marker says which part of the body it is on.
    for (const label of take.labels) {
      const marker = bodyMarkerOf(label);
      select.append(el('option', { value: label, textContent: marker ? `${label} — ${bodyPartName(marker)}` : label, translate: false }));
    }
    select.value = mapping.sources[i] ?? '';
    selects.set(part, select);
    const confidence = mapping.confidence[i];
    const sure = el('td', { className: confidence < UNSURE_BELOW ? 'unsure' : 'sure', textContent: mapping.sources[i] ? `${Math.round(100 * confidence)} %` : '—' });
    // The part is shown in the page's language (the core's English name is the mapping file's key), a body
    // marker's code after it, smaller; the joints are the file's names.
    const code = BODY_MARKERS.has(part) ? [' ', el('small', { className: 'marker-code', textContent: part, translate: false })] : [];
    return el('tr', {}, [el('th', { scope: 'row' }, [partName, ...code]), el('td', {}, [select]), sure]);
  });
  const chosen = () => {
    /** @type {Record<string, string>} */
    const parts = {};
    mapping.parts.forEach((part, /** @type {number} */ i) => {
      const value = /** @type {HTMLSelectElement} */ (selects.get(part)).value;  // one for every part, above
      if (value && value !== mapping.sources[i]) parts[part] = value;
      else if (value && mapping.confidence[i] < 1) parts[part] = value;  // confirmed by the user
    });
    return parts;
  };
  const status = el('p', { className: 'mapping-status' });
  // The size: the height found, typed over to rescale (the factor on the current scale goes into the fix).
  const height = heightM > 0
    ? el('input', { type: 'number', name: 'height', min: '0.5', max: '2.5', step: '0.01', value: heightM.toFixed(2) })
    : null;
  height?.setAttribute('aria-label', t('rigs:heightLabel'));
  const chosenScale = () => {
    const h = Number(height?.value);
    if (!height || !Number.isFinite(h) || Math.abs(h - heightM) < 0.005) return 0;
    return (mapping.scale || 1) * h / heightM;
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
      for (const [part, label] of Object.entries(doc.parts)) {
        const select = selects.get(part);
        if (select) select.value = label;
      }
      showMessage(status, message('studio:mapping.imported', { file: file.name, count: Object.keys(doc.parts).length }));
    } catch (error) {
      showMessage(status, message('studio:fileError', { file: file.name, error: errorMessage(error) }));
    }
  });
  const button = (/** @type {string} */ text, /** @type {() => unknown} */ onClick, className = '') => {
    const b = el('button', { type: 'button', textContent: text, className });
    b.addEventListener('click', onClick);
    return b;
  };
  const done = /** @type {Promise<void>} */ (new Promise((resolve) => dialog.addEventListener('close', () => { dialog.remove(); resolve(); })));
  dialog.append(
    assign ? el('h2', { textContent: t('rigs:assignTitle', { file: take.fileName || take.name }) })
      : el('h2', {}, messageNodes(message('studio:mapping.title', { name: take.fileName || take.name }))),
    assign ? el('p', { className: 'mapping-assign-intro', textContent: t('rigs:assignIntro') })
      : el('p', {}, messageNodes(message('studio:mapping.explain', { rig: mapping.rig ? rigName(mapping.rig) : message('studio:mapping.rigUnknown') }))),
    heightRow,
    el('table', {}, [el('thead', {}, [el('tr', {}, [el('th', { textContent: t('studio:mapping.part') }), el('th', { textContent: assign ? t('rigs:markerColumn') : t('studio:mapping.joint') }),
      el('th', { textContent: t('studio:mapping.sure') })])]), el('tbody', {}, rows)]),
    status,
    el('div', { className: 'mapping-buttons' }, [
      button(t('studio:mapping.apply'), async () => {
        if (!heightValid()) {
          status.textContent = t('rigs:heightInvalid');
          return;
        }
        dialog.close();
        await onApply(chosen(), { scale: chosenScale() });
      }, 'primary'),
      button(t('studio:mapping.export'), () => {
        const doc = exportDocument(chosen(), chosenScale());
        download(new Blob([JSON.stringify(doc, null, 1)], { type: 'application/json' }), `${(take.name || 'rig').replace(/[^\w.-]+/g, '_')}-mapping.json`);
      }),
      button(t('studio:mapping.import'), () => importInput.click()),
      button(t('studio:mapping.close'), () => dialog.close()),
      importInput,
    ]),
  );
  document.body.append(dialog);
  dialog.showModal();
  return done;
}

/**
 * Asks which of several animations to read (`title` a message); resolves with its index or null.
 * @param {import('./message-text.js').Message} title
 * @param {string[]} names
 * @param {number} defaultIndex
 * @returns {Promise<number | null>}
 */
export function chooseFromList(title, names, defaultIndex) {
  const dialog = el('dialog', { className: 'mapping-dialog' });
  dialog.setAttribute('aria-label', messageText(title));
  const select = el('select', { name: 'animation' });
  select.setAttribute('aria-label', t('studio:mapping.animation'));
  names.forEach((n, /** @type {number} */ i) => select.append(el('option', { value: String(i), textContent: n, translate: false })));
  select.value = String(defaultIndex);
  /** @type {number | null} */
  let result = null;
  const ok = el('button', { type: 'button', textContent: t('studio:mapping.open'), className: 'primary' });
  ok.addEventListener('click', () => { result = Number(select.value); dialog.close(); });
  const cancel = el('button', { type: 'button', textContent: t('studio:mapping.cancel') });
  cancel.addEventListener('click', () => dialog.close());
  dialog.append(el('h2', {}, messageNodes(title)), select, el('div', { className: 'mapping-buttons' }, [ok, cancel]));
  document.body.append(dialog);
  dialog.showModal();
  return new Promise((resolve) => dialog.addEventListener('close', () => { dialog.remove(); resolve(result); }));
}
