// The study owner's view on the study page: results, the designer, and the stored data (export as CSV or JSON
// Lines, delete). Participants never see it; in kiosk mode it sits behind the owner PIN.
import { readCollectedFiles } from './collected-files.js';
import { toCsv, toJsonLines } from './data-writers.js';
import { downloadText } from '../export/download.js';
import { localize, onLanguageChanged, t } from '../i18n/i18n.js';
import { mountLanguageSwitch } from '../i18n/language-switch.js';
import { CONDITION_COLUMNS, conditionRows, renderResults } from './results-view.js';
import { folderTakes, renderStudyDesigner } from './study-designer.js';
import { summarizeResults } from './summarize-results.js';
import { TRIAL_COLUMNS } from './trial-row.js';

// toCsv's columns are typed string[] (data-writers.js); it only reads them, so the frozen lists are passed as they are.

/** @typedef {import('./study-shapes').StudyConfig} StudyConfig */
/** @typedef {import('./study-shapes').TrialRow} TrialRow */
/**
 * What the owner view asks of the response store (response-store.js's openResponseStore).
 * @typedef {{trials(studyId?: string): Promise<TrialRow[]>, sessions(studyId: string): Promise<{status?: string}[]>,
 *   deleteStudy(studyId: string): Promise<void>}} OwnerStore
 */

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {string} [text]
 * @param {string} [className]
 */
const el = (tag, text, className) => {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  if (className) e.className = className;
  return e;
};

// The owner view on screen listens to language switches; a new one replaces the old one's listener.
/** @type {(() => void) | null} */
let stopRetelling = null;

/** @type {(id: string, ext: string) => string} */
const exportName = (id, ext) => `${id}-trials-${new Date().toISOString().slice(0, 19).replaceAll(':', '-')}.${ext}`;

/** Stored rows as exported: the internal key of the store left out. */
/** @param {TrialRow[]} rows */
const exported = (rows) => rows.map(({ row_key: _key, session_key: _session, ...row }) => row);

/** One row per row_id: a batch appended twice (JATOS after a lost acknowledgement) is counted once. */
/** @param {TrialRow[]} rows */
const firstPerRowId = (rows) => {
  const seen = new Set();
  return rows.filter((r) => !r.row_id || (!seen.has(r.row_id) && seen.add(r.row_id)));
};

/**
 * @param {HTMLElement} container
 * @param {{config: StudyConfig, performers: {index: number, name: string}[], store: OwnerStore, analysis: import('../session/analysis-session.js').AnalysisSession, source: string, baseUrl: string, onUse: (config: StudyConfig) => void, onClose: () => void}} options
 *   source: where the study came from (folder, link, device, default)
 */
export async function renderOwnerView(container, { config, performers, store, analysis, source, baseUrl, onUse, onClose }) {
  container.replaceChildren();
  const head = el('div', undefined, 'owner-head');
  // The study's id and performers' names are the owner's words, the same in every language.
  const id = el('span', config.id);
  id.translate = false;
  const heading = el('h2');
  heading.append(el('span'), id);
  head.append(heading);
  const names = performers.filter((p) => !config.stimuli.performers || config.stimuli.performers.includes(p.index)).map((p) => p.name);
  const summary = el('p', undefined, 'muted owner-study');
  const namesShown = el('span', names.join(', '));
  namesShown.translate = false;
  const close = el('button', t('study:owner.back'));
  close.type = 'button';
  close.addEventListener('click', onClose);
  const language = mountLanguageSwitch(el('select', undefined, 'language-select'));
  head.append(summary, el('div', undefined, 'owner-head-actions'));
  /** @type {HTMLElement} */ (head.lastChild).append(language, close);
  const tabs = el('nav', undefined, 'owner-tabs');
  /** @type {Record<string, HTMLElement>} */
  const panels = {};
  for (const [name, label] of [['results', 'study:owner.results'], ['data', 'study:owner.data'], ['design', 'study:owner.design']]) {
    const tab = localize(el('button', undefined, 'owner-tab'), { text: label });
    tab.type = 'button';
    tab.dataset.tab = name;
    tab.addEventListener('click', () => select(name));
    tabs.append(tab);
    panels[name] = el('section', undefined, `owner-panel owner-${name}`);
  }
  /** @param {string} name */
  const select = (name) => {
    for (const [key, panel] of Object.entries(panels)) panel.hidden = key !== name;
    for (const tab of tabs.children) tab.setAttribute('aria-pressed', String(/** @type {HTMLElement} */ (tab).dataset.tab === name));
  };
  container.append(head, tabs, ...Object.values(panels));

  // Redrawn on a language switch (the texts with values); the designer redraws itself.
  const retell = () => {
    /** @type {ChildNode} */ (heading.firstChild).textContent = `${t('study:owner.label')} · `;
    // The study this page runs now (what Results and Data are about), not the one being designed.
    summary.replaceChildren(`${t('study:owner.runningNow')} ${t(config.stimuli.source === 'file' ? 'study:owner.takes' : 'study:owner.demoPerformers')}: `, namesShown,
      ` · ${t('study:owner.summary', { dims: config.dimensions.join(', '), approach: config.approach, source: t(`study:owner.from.${source}`) })}`);
    close.textContent = t('study:owner.back');
  };
  retell();
  stopRetelling?.();
  stopRetelling = onLanguageChanged(() => {
    retell();
    refresh();
  });
  // The collected files the owner loaded (readCollectedFiles), counted instead of this browser's answers.
  /** @type {ReturnType<typeof readCollectedFiles> | null} */
  let collected = null;
  const collectedInput = el('input', undefined, 'results-load-input');
  Object.assign(collectedInput, { type: 'file', multiple: true, hidden: true, name: 'collected-files', accept: '.jsonl,.ndjson,.csv,.json,.txt,.zip,.jrzip' });
  collectedInput.addEventListener('change', async () => {
    const files = await Promise.all([.../** @type {FileList} */ (collectedInput.files)].map(async (f) => ({ name: f.name, bytes: new Uint8Array(await f.arrayBuffer()) })));
    collectedInput.value = '';
    if (!files.length) return;
    collected = readCollectedFiles(files);
    await refresh();
  });
  /** @param {TrialRow[]} rows */
  const resultsActions = (rows) => {
    /** @type {(text: string, onClick: () => void, className?: string) => HTMLButtonElement} */
    const button = (text, onClick, className) => {
      const b = el('button', text, className);
      b.type = 'button';
      b.addEventListener('click', onClick);
      return b;
    };
    const actions = el('div', undefined, 'owner-actions');
    actions.append(
      button(t('study:results.loadFiles'), () => collectedInput.click(), collected ? '' : 'study-primary'),
      ...(collected ? [button(t('study:results.showLocal'), async () => {
        collected = null;
        await refresh();
      })] : []),
      button(t('study:owner.exportConditions'), () => downloadText(toCsv(conditionRows(/** @type {import('./study-types').ResultsSummary} */ (summarizeResults(rows))), /** @type {string[]} */ (CONDITION_COLUMNS)), exportName(`${config.id}-conditions`, 'csv'), 'text/csv')),
      collectedInput,
    );
    return [actions, el('p', t('study:results.loadHint'), 'muted results-load-hint')];
  };
  const refresh = async () => {
    const rows = await store.trials(config.id);
    const sessions = await store.sessions(config.id);
    const counted = collected ? /** @type {TrialRow[]} */ (collected.rows) : firstPerRowId(rows);
    renderResults(panels.results, counted, collected ? { kind: 'files', ...collected } : { kind: 'local' });
    /** @type {HTMLElement} */ (panels.results.querySelector('.results-counting')).append(...resultsActions(counted));
    renderData(panels.data, rows, sessions);
  };
  /** @type {(panel: HTMLElement, rows: TrialRow[], sessions: {status?: string}[]) => void} */
  const renderData = (panel, rows, sessions) => {
    panel.replaceChildren();
    const finished = sessions.filter((s) => s.status === 'finished').length;
    panel.append(el('p', t('study:owner.stored', { rows: rows.length, sessions: sessions.length, finished })));
    const actions = el('div', undefined, 'owner-actions');
    const csv = el('button', t('study:owner.exportCsv'), 'study-primary');
    csv.type = 'button';
    csv.addEventListener('click', async () => downloadText(toCsv(exported(await store.trials(config.id)), /** @type {string[]} */ (TRIAL_COLUMNS)), exportName(config.id, 'csv'), 'text/csv'));
    const jsonl = el('button', t('study:owner.exportJsonl'));
    jsonl.type = 'button';
    jsonl.addEventListener('click', async () => downloadText(toJsonLines(exported(await store.trials(config.id))), exportName(config.id, 'jsonl'), 'application/x-ndjson'));
    const all = el('button', t('study:owner.exportAll'));
    all.type = 'button';
    all.addEventListener('click', async () => downloadText(toCsv(exported(await store.trials()), /** @type {string[]} */ (TRIAL_COLUMNS)), exportName('all-studies', 'csv'), 'text/csv'));
    const remove = el('button', t('study:owner.delete'), 'danger');
    remove.type = 'button';
    remove.addEventListener('click', async () => {
      if (!confirm(t('study:owner.confirmDelete', { rows: rows.length, id: config.id }))) return;
      await store.deleteStudy(config.id);
      await refresh();
    });
    actions.append(csv, jsonl, all, remove);
    panel.append(actions);
  };
  const takes = source === 'folder' && config.stimuli.source === 'file' ? folderTakes(config, baseUrl) : [];
  renderStudyDesigner(panels.design, { config, performers, onUse, analysis, takes });
  select('results');
  await refresh();
}
