// The exhibit owner's panel, opened through the study kiosk's PIN keypad (web/src/study/pin-gate.js): the
// visitors' mini-study results (the study page's results view, web/src/study/results-view.js) with their CSV
// export, and the exhibit's settings: open as an exhibit in this browser, idle time, whether visitors may open
// files, the PIN, and "visitors start from what is on screen now". Only this panel writes the settings.
import { localize, t } from '../i18n/i18n.js';
import { downloadText } from '../export/download.js';
import { toCsv } from '../study/data-writers.js';
import { renderResults } from '../study/results-view.js';
import { TRIAL_COLUMNS } from '../study/trial-row.js';
import { EXHIBIT_STUDY_ID } from './exhibit-answer-row.js';
import { MIN_OWNER_IDLE_SECONDS, saveExhibitSettings } from './exhibit-settings.js';
import { saveOwnerTakes } from './exhibit-takes-store.js';

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {string} [className]
 * @param {{text?: string}} [keys]
 * @returns {HTMLElementTagNameMap[K]}
 */
function element(tag, className, keys) {
  const e = keys ? localize(document.createElement(tag), keys) : document.createElement(tag);
  if (className) e.className = className;
  if (e instanceof HTMLButtonElement) e.type = 'button';
  return e;
}

/**
 * @param {string} labelKey
 * @param {HTMLInputElement} input
 */
function field(labelKey, input) {
  const label = element('label', 'exhibit-owner-field');
  label.append(element('span', '', { text: labelKey }), input);
  return label;
}

const exportName = () => `exhibit-answers-${new Date().toISOString().slice(0, 19).replaceAll(':', '-')}.csv`;

/**
 * The exhibit's dance: the owner's own takes and music (kept for every reload), or the built-in demo.
 * @param {{onTakes: (files: File[]) => Promise<void>, note: HTMLElement}} context
 */
function dancePicker({ onTakes, note }) {
  const input = Object.assign(document.createElement('input'), { type: 'file', multiple: true, hidden: true, name: 'exhibit-takes' });
  input.accept = '.c3d,.trc,.bvh,.asf,.amc,.json,.csv,.fbx,.glb,.gltf,.wav,.mp3,.ogg,.flac,.m4a,audio/*';
  const choose = element('button', 'exhibit-owner-takes', { text: 'exhibit:owner.chooseTakes' });
  choose.addEventListener('click', () => input.click());
  const demo = element('button', 'exhibit-owner-demo', { text: 'exhibit:owner.useDemo' });
  /** @param {File[]} files */
  const use = async (files) => {
    try {
      await saveOwnerTakes(files);
      note.textContent = t(files.length ? 'exhibit:owner.takesSaved' : 'exhibit:owner.demoSaved', { files: files.length });
    } catch {
      note.textContent = t('exhibit:owner.notSaved');
    }
    await onTakes(files);
  };
  input.addEventListener('change', () => {
    if (input.files?.length) use([...input.files]);
    input.value = '';
  });
  demo.addEventListener('click', () => use([]));
  const box = element('div', 'exhibit-owner-dance');
  const buttons = element('div', 'exhibit-owner-actions');
  buttons.append(choose, demo, input);
  box.append(element('h3', '', { text: 'exhibit:owner.dance' }), element('p', 'exhibit-owner-hint', { text: 'exhibit:owner.danceHint' }), buttons);
  return box;
}

/**
 * @param {HTMLElement} parent
 * @param {{settings: import('./exhibit-settings.js').ExhibitSettings, store: Promise<import('../study/study-types').ResponseStore>,
 *   currentStart: () => import('./exhibit-settings.js').ExhibitStart, onSaved: (settings: import('./exhibit-settings.js').ExhibitSettings) => void,
 *   onStudio: () => void, onTakes: (files: File[]) => Promise<void>}} context onStudio: show the full studio (to
 *   set the thresholds visitors start from); onTakes: open the owner's files (none: the demo)
 */
export async function openOwnerPanel(parent, { settings, store, currentStart, onSaved, onStudio, onTakes }) {
  const panel = element('section', 'exhibit-owner');
  panel.setAttribute('role', 'dialog');
  const close = element('button', 'exhibit-owner-close', { text: 'exhibit:owner.close' });
  close.addEventListener('click', () => panel.remove());
  const top = element('div', 'exhibit-owner-top');
  top.append(element('h2', '', { text: 'exhibit:owner.title' }), close);
  panel.setAttribute('aria-label', t('exhibit:owner.title'));

  // Results: every stored answer of the exhibit's mini study.
  const results = element('div', 'exhibit-owner-results');
  // the exhibit's rows have these columns (exhibit-answer-row.js)
  const rows = /** @type {import('./exhibit-types').StoredTrialRow[]} */ (await (await store).trials(EXHIBIT_STUDY_ID).catch(() => []));
  const count = element('p', 'exhibit-owner-count');
  count.textContent = t('exhibit:owner.count', { count: rows.length, visitors: t('exhibit:owner.visitors', { count: new Set(rows.map((r) => r.session_id)).size }) });
  renderResults(results, rows);
  const exportCsv = element('button', 'exhibit-owner-export', { text: 'exhibit:owner.export' });
  exportCsv.addEventListener('click', () => {
    const exported = rows.map(({ row_key: _key, session_key: _session, ...row }) => row);
    // toCsv only reads the columns (its parameter could be readonly).
    downloadText(toCsv(exported, /** @type {string[]} */ (TRIAL_COLUMNS)), exportName(), 'text/csv');
  });

  // Settings.
  const draft = structuredClone(settings);
  const enabled = Object.assign(document.createElement('input'), { type: 'checkbox', checked: draft.enabled, name: 'exhibit-enabled' });
  const idle = Object.assign(document.createElement('input'), { type: 'number', min: String(MIN_OWNER_IDLE_SECONDS), step: '1', value: String(draft.idleSeconds), name: 'exhibit-idle' });
  const files = Object.assign(document.createElement('input'), { type: 'checkbox', checked: draft.allowFiles, name: 'exhibit-files' });
  const pin = Object.assign(document.createElement('input'), { type: 'text', inputMode: 'numeric', pattern: '[0-9]{4,8}', value: draft.pin, name: 'exhibit-pin' });
  const note = element('p', 'exhibit-owner-note');
  note.setAttribute('role', 'status');
  const useScreen = element('button', 'exhibit-owner-start', { text: 'exhibit:owner.useScreen' });
  const studio = element('button', 'exhibit-owner-studio', { text: 'exhibit:owner.studio' });
  const save = element('button', 'exhibit-owner-save', { text: 'exhibit:owner.save' });
  const leave = element('a', 'exhibit-owner-leave button', { text: 'exhibit:owner.leave' });
  leave.href = `${location.pathname}?exhibit=0`;

  /** @param {string} messageKey */
  const saveDraft = (messageKey) => {
    draft.enabled = enabled.checked;
    draft.allowFiles = files.checked;
    const seconds = Number(idle.value);
    const okIdle = Number.isInteger(seconds) && seconds >= MIN_OWNER_IDLE_SECONDS;
    const okPin = /^[0-9]{4,8}$/.test(pin.value.trim());
    if (!okIdle || !okPin) {
      note.textContent = t(!okIdle ? 'exhibit:owner.badIdle' : 'exhibit:owner.badPin', { min: MIN_OWNER_IDLE_SECONDS });
      return;
    }
    draft.idleSeconds = seconds;
    draft.pin = pin.value.trim();
    note.textContent = t(saveExhibitSettings(draft) ? messageKey : 'exhibit:owner.notSaved');
    onSaved(structuredClone(draft));
  };
  save.addEventListener('click', () => saveDraft('exhibit:owner.saved'));
  useScreen.addEventListener('click', () => {
    draft.start = currentStart();
    saveDraft('exhibit:owner.startSaved');
  });
  studio.addEventListener('click', () => {
    onStudio();
    panel.remove();
  });

  const settingsBox = element('div', 'exhibit-owner-settings');
  settingsBox.append(element('h3', '', { text: 'exhibit:owner.settings' }),
    field('exhibit:owner.enabled', enabled), field('exhibit:owner.idle', idle), field('exhibit:owner.files', files),
    field('exhibit:owner.pin', pin), element('p', 'exhibit-owner-hint', { text: 'exhibit:owner.startHint' }));
  const actions = element('div', 'exhibit-owner-actions');
  actions.append(save, useScreen, studio, leave);
  settingsBox.append(actions, note);

  const resultsBox = element('div', 'exhibit-owner-results-box');
  resultsBox.append(element('h3', '', { text: 'exhibit:owner.results' }), count, exportCsv, results);
  panel.append(top, settingsBox, dancePicker({ onTakes, note }), resultsBox);
  parent.append(panel);
  return panel;
}
