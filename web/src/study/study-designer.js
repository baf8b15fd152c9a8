// The study designer (owner view): the stimulus takes (the researcher's own files or folders, or the demo),
// performers, the design (the original in the middle, or the two reconstructions alone), dimensions, approach,
// sequences, repetitions, seed, the study's texts per language (title, question, answer buttons, consent,
// instructions), where the answers go, the completion URL and the recruitment link, kiosk settings; every change
// checked against the schema with its messages shown. A study is saved as a JSON file, carried in a link, or
// downloaded as a study folder (.zip) or JATOS archive (.jzip).
import { download, downloadText } from '../export/download.js';
import { LANGUAGE_NAMES } from '../i18n/catalogues.js';
import { onLanguageChanged, t } from '../i18n/i18n.js';
import { writeStimuli } from './precomputed-stimuli.js';
import { prolificLink } from './platform-ids.js';
import { collectionOf, compactStudyConfig, defaultStudyConfig, describeConfigErrors, Design, encodeStudyHash, fieldAt, freshStudyId, parseStudyConfig,
  parseStudyJson } from './study-config.js';
import { targetBlockedBy, targetOrigin } from './study-csp.js';
import { fileStimuli, jatosArchive, studyFolderFiles, zipFolder } from './study-folder.js';
import { openStudyTake } from './study-take-loader.js';
import { takeGroups, takeName } from './take-files.js';
import { errorMessage } from '../ui/error-message.js';
import { messageText } from '../ui/message-text.js';

/** @typedef {import('./study-shapes').StudyConfig} StudyConfig */
/** @typedef {import('../session/analysis-session.js').AnalysisSession} AnalysisSession */
/**
 * A take file: one the owner picked, or one of a loaded study folder (fetched from its address).
 * @typedef {File | {name: string, url: string}} TakeFile
 */
/**
 * A stimulus take of the designer: what openStudyTake gives for picked files, or folderTakes for a loaded folder
 * (files only: no positions, fps or frame count until opened again).
 * @typedef {{name: string, keyposeFrames: number[], musicStartS: number,
 *   files: {motion: TakeFile, music?: TakeFile, companion?: TakeFile},
 *   fps?: number, frameCount?: number, positions?: Float32Array}} DesignerTake
 */
/** @typedef {{index: number, name: string}} DesignerPerformer */
/** @typedef {HTMLInputElement | HTMLTextAreaElement} TextBox */

/**
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {Record<string, any>} [props] `text`, `dataset`, else DOM properties by name (any: each has its own type)
 * @param {(Node | string)[]} [children]
 * @returns {HTMLElementTagNameMap[K]}
 */
const el = (tag, props = {}, children = []) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === 'text') e.textContent = v;
    else if (k === 'dataset') Object.assign(e.dataset, v);
    else /** @type {Record<string, unknown>} */ (/** @type {unknown} */ (e))[k] = v;
  }
  e.append(...children);
  return e;
};

/** @type {(label: string, input: HTMLElement, hint?: string) => HTMLLabelElement} */
const field = (label, input, hint) => el('label', { className: 'designer-field' }, [
  el('span', { className: 'designer-label', text: label }), input, ...(hint ? [el('span', { className: 'designer-hint', text: hint })] : []),
]);
/** @type {(input: HTMLElement, label: string) => HTMLLabelElement} */
const check = (input, label) => el('label', { className: 'designer-check' }, [input, document.createTextNode(label)]);

/** @param {string} text */
const numberList = (text) => text.split(/[\s,]+/).filter(Boolean).map(Number);

// A study text as the designer edits it: one box per language. Only English given: a plain string (what older
// studies have, shown in every language); otherwise one text per language.
/** @type {('en' | 'ja')[]} */
const EDITED_LANGUAGES = ['en', 'ja'];
/** @type {(value: import('./study-shapes').StudyText | undefined) => Record<string, string>} */
const textsOf = (value) => (typeof value === 'string' ? { en: value } : value ?? {});
/** @param {Record<string, TextBox>} boxes */
function textFromBoxes(boxes) {
  const given = Object.fromEntries(EDITED_LANGUAGES.map((code) => [code, boxes[code].value.trim()]).filter(([, text]) => text));
  const codes = Object.keys(given);
  if (!codes.length) return undefined;
  return codes.length === 1 && codes[0] === 'en' ? given.en : given;
}

// The designer on screen redraws itself on a language switch; a new one replaces the old one's listener.
/** @type {(() => void) | null} */
let stopRedrawing = null;
/** @param {string} url */
const isLoopback = (url) => ['127.0.0.1', 'localhost', '[::1]'].includes(new URL(url).hostname);

/**
 * The takes of a study loaded from a folder, as designer takes whose files are fetched from that folder.
 * @param {StudyConfig} config
 * @param {string} baseUrl
 * @returns {DesignerTake[]}
 */
export function folderTakes(config, baseUrl) {
  return (config.stimuli.takes ?? []).map((t) => {
    // Called with the take's file (required) and with music and companion only when given: never undefined.
    const ref = (/** @type {string} */ path) => /** @type {{name: string, url: string}} */ (path ? { name: path.split('/').pop(), url: new URL(path, baseUrl).href } : undefined);
    return { name: t.name, keyposeFrames: t.keyposeFrames ?? [], musicStartS: t.musicStartS ?? 0, files: { motion: ref(t.file), ...(t.music ? { music: ref(t.music) } : {}), ...(t.companion ? { companion: ref(t.companion) } : {}) } };
  });
}

/** @param {Blob | {url: string}} file a picked file, or the address of one */
async function readFile(file) {
  if (file instanceof Blob) return new Uint8Array(await file.arrayBuffer());
  const response = await fetch(file.url, { credentials: 'same-origin' });
  if (!response.ok) throw new Error(t('study:designer.notLoaded', { file: file.url, status: response.status }));
  return new Uint8Array(await response.arrayBuffer());
}

/** The built study page's files, as listed by the build (vite.config.js writes study-app-files.json). */
async function builtAppFiles() {
  const list = await fetch('study-app-files.json', { cache: 'no-cache' });
  if (!list.ok) throw new Error(t('study:designer.notBuilt'));
  const files = new Map();
  for (const path of await list.json()) files.set(path, await readFile({ url: new URL(path, location.href).href }));
  return files;
}

// Participants load the stimuli precomputed unless the researcher unticks it: on DANCE_W_14 that is about a sixth
// of the take's bytes and no 3 to 4.6 s rebuild before the welcome screen (docs/study.md, section 1).
const PRECOMPUTE_BY_DEFAULT = true;

/**
 * The core's lowDim on the chosen takes, as each participant's browser would run it (it clips dimensions to what
 * the eigen prototypes have): {problem} when they cannot give the study's reconstructions, else {stimuli} for
 * stimuli.bin; null for takes of a loaded folder (checked when they were made; their positions are not here).
 * @param {AnalysisSession} analysis
 * @param {StudyConfig} study
 * @param {DesignerTake[]} takes
 */
async function stimuliOfTakes(analysis, study, takes) {
  const list = study.stimuli.performers ?? takes.map((_, i) => i);
  const chosen = list.map((i) => takes[i]);
  if (!chosen.every((t) => t.positions)) return null;
  const lowDim = await analysis.rebuildTakes({
    // (every chosen take has its positions and fps: checked above)
    takes: chosen.map((t) => ({ positions: /** @type {Float32Array} */ (t.positions), fps: /** @type {number} */ (t.fps), keyposeFrames: Int32Array.from(t.keyposeFrames) })),
    dims: Int32Array.from(study.dimensions), approach: study.approach,
  });
  const wrong = study.dimensions.find((d, i) => lowDim.dims[i] !== d);
  if (wrong !== undefined) return { problem: t('study:designer.tooManyDims', { wrong, max: lowDim.maxDims }) };
  const stimuli = {
    dimensions: study.dimensions, approach: study.approach,
    takes: lowDim.takes.map((made, i) => ({ index: list[i], name: chosen[i].name, fps: made.fps, original: made.original, keypose: made.keypose, uniform: made.uniform })),
  };
  return { stimuli };
}

// The study's texts the designer edits, each one box per language: [field path, the English box's name (older
// e2e and habits), long text, the key of its placeholder].
/** @type {[string, string, boolean, string][]} */
const EDITED_TEXTS = [
  ['title', 'title', false, 'builtInTitle'],
  ['question', 'question', false, 'builtInQuestion'],
  ['answerLabels.left', 'answerLeft', false, 'builtInAnswer'],
  ['answerLabels.right', 'answerRight', false, 'builtInAnswer'],
  ['consentText', 'consentText', true, 'builtInText'],
  ['instructionsText', 'instructionsText', true, 'builtInText'],
  ['finishedText', 'finishedText', true, 'noText'],
  ['kiosk.consentText', 'kioskConsentText', true, 'builtInVisitorConsent'],
];

/** @param {StudyConfig} current */
function studyTextBoxes(current) {
  /** @type {Record<string, Record<string, TextBox>>} */
  const boxes = {};
  for (const [path, name, long, builtIn] of EDITED_TEXTS) {
    const given = textsOf(fieldAt(current, path));
    boxes[path] = Object.fromEntries(EDITED_LANGUAGES.map((code) => [code, el(long ? 'textarea' : 'input', {
      ...(long ? { rows: 4 } : { type: 'text' }), value: given[code] ?? '', name: code === 'en' ? name : `${name}-${code}`, lang: code,
      placeholder: t(code === 'en' ? `study:designer.${builtIn}` : 'study:designer.englishShown'),
    })]));
  }
  return boxes;
}

/** @type {(boxes: Record<string, Record<string, TextBox>>, path: string, label: string, hint?: string) => HTMLFieldSetElement} */
const textFieldset = (boxes, path, label, hint) => el('fieldset', { className: 'designer-field designer-texts' }, [
  el('legend', { text: label }),
  ...EDITED_LANGUAGES.map((code) => el('label', { className: 'designer-text' }, [el('span', { className: 'designer-hint', text: LANGUAGE_NAMES[code] }), boxes[path][code]])),
  ...(hint ? [el('span', { className: 'designer-hint', text: hint })] : []),
]);

/** @type {(value: string, text: string) => HTMLOptionElement} */
const option = (value, text) => el('option', { value, text });

/** The form's controls for the study's settings (its texts are studyTextBoxes). */
/**
 * @param {StudyConfig} current
 * @param {{possible: boolean, checked: boolean}} precompute
 */
function settingInputs(current, precompute) {
  const collection = collectionOf(current);
  const inputs = {
    id: el('input', { type: 'text', value: current.id, name: 'id', spellcheck: false }),
    design: el('select', { name: 'design' }, [option(Design.REFERENCE, t('study:designer.designReference')), option(Design.NO_REFERENCE, t('study:designer.designNoReference'))]),
    dimensions: el('input', { type: 'text', value: current.dimensions.join(', '), name: 'dimensions' }),
    approach: el('select', { name: 'approach' }, [option('1', t('study:designer.approach1')), option('2', t('study:designer.approach2'))]),
    sequences: el('input', { type: 'number', min: 1, value: current.sequences ?? '', name: 'sequences', placeholder: t('study:designer.all') }),
    repetitions: el('input', { type: 'number', min: 1, max: 10, value: current.repetitions, name: 'repetitions' }),
    playsPerTrial: el('input', { type: 'number', min: 1, max: 10, value: current.playsPerTrial, name: 'playsPerTrial' }),
    seed: el('input', { type: 'number', min: 0, value: current.seed, name: 'seed' }),
    practice: el('input', { type: 'checkbox', checked: current.practice, name: 'practice' }),
    attentionCheck: el('input', { type: 'checkbox', checked: current.attentionCheck, name: 'attentionCheck' }),
    askWhatLookedAt: el('input', { type: 'checkbox', checked: current.askWhatLookedAt, name: 'askWhatLookedAt' }),
    watchBeforeAnswer: el('input', { type: 'checkbox', checked: current.watchBeforeAnswer, name: 'watchBeforeAnswer' }),
    precompute: el('input', { type: 'checkbox', checked: precompute.checked, disabled: !precompute.possible, name: 'precompute' }),
    completionUrl: el('input', { type: 'url', value: current.completionUrl, name: 'completionUrl', placeholder: 'https://app.prolific.com/submissions/complete?cc=…' }),
    studyUrl: el('input', { type: 'url', value: current.studyUrl, name: 'studyUrl', placeholder: 'https://your.server/study/' }),
    target: el('select', { name: 'target' }, [
      option('browser', t('study:designer.targetBrowser')), option('post', t('study:designer.targetPost')),
      option('jatos', 'JATOS'), option('datapipe', t('study:designer.targetDataPipe'))]),
    endpoint: el('input', { type: 'url', value: collection.endpoint, name: 'endpoint', placeholder: 'https://your.server/collect' }),
    experimentId: el('input', { type: 'text', value: collection.experimentId, name: 'experimentId', placeholder: t('study:designer.experimentIdPlaceholder'), spellcheck: false }),
    kioskEnabled: el('input', { type: 'checkbox', checked: current.kiosk.enabled, name: 'kioskEnabled' }),
    idleSeconds: el('input', { type: 'number', min: 10, value: current.kiosk.idleSeconds, name: 'idleSeconds' }),
    pin: el('input', { type: 'text', inputMode: 'numeric', value: current.kiosk.pin, name: 'pin' }),
  };
  inputs.design.value = current.design;
  inputs.approach.value = String(current.approach);
  inputs.target.value = collection.target;
  return inputs;
}

/** @param {Record<string, unknown>} object */
const withoutUndefined = (object) => Object.fromEntries(Object.entries(object).filter(([, value]) => value !== undefined));

/**
 * The form's parts.
 * @typedef {{inputs: ReturnType<typeof settingInputs>, boxes: ReturnType<typeof studyTextBoxes>,
 *   performerBoxes: ReturnType<typeof performerChoices>, performers: DesignerPerformer[], takes: DesignerTake[]}} DesignerForm
 */

/**
 * The study as the form says it (unchecked: parseStudyConfig checks it).
 * @param {DesignerForm & {current: StudyConfig}} form
 */
function readForm({ current, inputs, boxes, performerBoxes, performers, takes }) {
  /** @param {HTMLInputElement} input */
  const optionalInt = (input) => (input.value === '' ? undefined : Number(input.value));
  /** @param {string} path */
  const text = (path) => textFromBoxes(boxes[path]);
  const selected = performerBoxes.filter((b) => b.box.checked).map((b) => b.p.index);
  const subset = selected.length === performers.length ? undefined : selected;
  const target = inputs.target.value;
  const answerLabels = withoutUndefined({ left: text('answerLabels.left'), right: text('answerLabels.right') });
  const stimuli = takes.length ? fileStimuli(takes, subset, inputs.precompute.checked) : withoutUndefined({ ...current.stimuli, performers: subset });
  return withoutUndefined({
    ...current,
    id: inputs.id.value.trim(), title: text('title'), design: inputs.design.value, question: text('question'),
    answerLabels: Object.keys(answerLabels).length ? answerLabels : undefined,
    stimuli, dimensions: numberList(inputs.dimensions.value), approach: Number(inputs.approach.value),
    sequences: optionalInt(inputs.sequences), repetitions: optionalInt(inputs.repetitions), playsPerTrial: optionalInt(inputs.playsPerTrial),
    seed: optionalInt(inputs.seed), practice: inputs.practice.checked, attentionCheck: inputs.attentionCheck.checked,
    askWhatLookedAt: inputs.askWhatLookedAt.checked, watchBeforeAnswer: inputs.watchBeforeAnswer.checked,
    consentText: text('consentText'), instructionsText: text('instructionsText'), finishedText: text('finishedText'),
    completionUrl: inputs.completionUrl.value.trim(), studyUrl: inputs.studyUrl.value.trim(), postEndpoint: '',
    collection: { target, endpoint: target === 'post' ? inputs.endpoint.value.trim() : '', experimentId: target === 'datapipe' ? inputs.experimentId.value.trim() : '' },
    kiosk: withoutUndefined({ enabled: inputs.kioskEnabled.checked, idleSeconds: optionalInt(inputs.idleSeconds), pin: inputs.pin.value.trim(),
      consentText: text('kiosk.consentText') }),
  });
}

// Why this page cannot run the study itself (from a link or "use on this device"), or null.
/** @param {StudyConfig} study */
function notRunnableHere(study) {
  if (study.stimuli.source === 'file') return t('study:designer.runsFromFolder');
  return targetBlockedBy(collectionOf(study), location.origin);
}

// Why the exported folder could not deliver, or null: its policy allows the target's origin, but an https page
// may not send to plain http.
/** @param {StudyConfig} study */
function notExportable(study) {
  const c = collectionOf(study);
  if (c.target === 'post' && new URL(c.endpoint).protocol === 'http:' && !isLoopback(c.endpoint)) {
    return t('study:designer.postMustBeHttps', { origin: new URL(c.endpoint).origin });
  }
  return null;
}

/** What the owner should know about a valid study: where its answers go, and why a button is off. */
/**
 * @param {StudyConfig} study
 * @param {string | null} here
 * @param {string | null} exportProblem
 */
function studyWarnings(study, here, exportProblem) {
  const c = collectionOf(study);
  const told = [];
  if (study.completionUrl && c.target === 'browser') told.push(t('study:designer.warnGoNowhere'));
  if (here) told.push(t('study:designer.linkOff', { reason: here }));
  if (exportProblem) told.push(t('study:designer.folderOff', { reason: exportProblem }));
  if (targetOrigin(c)) told.push(t('study:designer.policyAllows', { origin: targetOrigin(c) }));
  return told.join(' ');
}

/** The link carrying the study itself (a demo study this page can run), or '' when it cannot. */
/**
 * @param {StudyConfig} study
 * @param {string | null} here
 */
function studyLink(study, here) {
  if (here) return '';
  const url = new URL(location.href);
  url.search = study.kiosk.enabled ? '?kiosk=1' : '';
  url.hash = encodeStudyHash(study);
  return url.href;
}

/**
 * Opens the picked files as takes (one per folder of a picked folder, named by it; loose files as one take) and
 * adds them to `takes`, each name told apart from those in use.
 * @param {AnalysisSession} analysis
 * @param {File[]} files
 * @param {DesignerTake[]} takes
 * @returns {Promise<string[]>} what to tell the owner (the loader's messages)
 */
async function openTakes(analysis, files, takes) {
  const groups = takeGroups(files);
  if (!groups.length) return [t('study:designer.noTakeInFolder')];
  const told = [];
  for (const group of groups) {
    const { take, messages } = await openStudyTake(analysis, /** @type {File[]} */ (group.files));  // takeGroups keeps the Files it was given
    told.push(...messages.map((m) => messageText(m.text)));  // the loader's messages are {key, values}
    if (!take) continue;
    take.name = takeName(take.name, group.folder, takes.map((other) => other.name));
    takes.push(take);
  }
  return told;
}

/**
 * Makes the study folder (or the JATOS archive) and downloads it; says in `notes` how it went.
 * @param {AnalysisSession} analysis
 * @param {StudyConfig} current
 * @param {DesignerTake[]} takes
 * @param {boolean} jatos
 * @param {HTMLElement} notes
 */
async function exportFolder(analysis, current, takes, jatos, notes) {
  /** @type {StudyConfig} */
  const study = jatos ? { ...current, collection: { target: 'jatos', endpoint: '', experimentId: '' }, postEndpoint: '' } : current;
  notes.textContent = t('study:designer.checking');
  try {
    const made = takes.length ? await stimuliOfTakes(analysis, study, takes) : null;
    if (made?.problem) {
      notes.textContent = t('study:designer.notMade', { reason: made.problem });
      return;
    }
    notes.textContent = t('study:designer.assembling');
    if (study.stimuli.precomputed && !made?.stimuli) throw new Error(t('study:designer.precomputeNeedsTakes'));
    // (made has its stimuli here: checked just above)
    const stimuli = study.stimuli.precomputed ? writeStimuli(/** @type {{stimuli: Parameters<typeof writeStimuli>[0]}} */ (made).stimuli) : undefined;
    const files = await studyFolderFiles({ config: study, takes, readFile: /** @type {(file: any) => Promise<Uint8Array>} the folder's files are picked Files */ (readFile), appFiles: await builtAppFiles(), stimuli });
    const bytes = jatos ? jatosArchive(files, study) : zipFolder(files);
    download(new Blob([bytes], { type: 'application/zip' }), `${study.id}${jatos ? '.jzip' : '-study-folder.zip'}`);
    notes.textContent = t(jatos ? 'study:designer.madeJatos' : 'study:designer.madeFolder', { files: files.size, mb: (bytes.length / 1e6).toFixed(1) });
  } catch (error) {
    notes.textContent = t('study:designer.couldNotMake', { reason: messageText(errorMessage(error)) });
  }
}

/**
 * @param {string} text
 * @param {() => void} onClick
 * @param {string} [className]
 */
const button = (text, onClick, className = '') => {
  const b = el('button', { type: 'button', text, className });
  b.addEventListener('click', onClick);
  return b;
};

/** The takes as a list: each name editable (recorded as stimulus_take), its files and keyposes, a remove button. */
/**
 * @param {DesignerTake[]} takes
 * @param {{rename: (i: number, name: string) => void, remove: (i: number) => void}} actions
 */
function takeListView(takes, { rename, remove }) {
  return el('ol', { className: 'designer-takes' }, takes.map((take, i) => {
    const name = el('input', { type: 'text', value: take.name, name: `take-name-${i}`, spellcheck: false, translate: false });
    name.addEventListener('change', () => rename(i, name.value.trim()));
    const files = el('span', { className: 'designer-hint', text: `${take.files.motion.name}${take.files.music ? ` + ${take.files.music.name}` : ''}`, translate: false });
    const info = t('study:designer.takeInfo', { frames: take.frameCount ?? '?', fps: take.fps ?? '?', keyposes: take.keyposeFrames.length });
    return el('li', { className: 'designer-take' }, [name, files, el('span', { className: 'designer-hint', text: info }), button(t('study:designer.remove'), () => remove(i))]);
  }));
}

/** One box per performer, ticked when the study shows it. */
/**
 * @param {DesignerPerformer[]} performers
 * @param {StudyConfig} current
 */
function performerChoices(performers, current) {
  const chosen = new Set(current.stimuli.performers ?? performers.map((p) => p.index));
  return performers.map((p) => {
    const box = el('input', { type: 'checkbox', checked: chosen.has(p.index), value: String(p.index), name: 'performer' });
    const label = check(box, p.name);
    label.translate = false;  // a performer's name, as the take or the demo gives it
    return { p, box, label };
  });
}

/**
 * Shows what a checked study allows: which buttons work (and why not), the warnings, its own link and the Prolific
 * link; a wrong study (null) switches off everything but the folder buttons, which check it again when clicked.
 * @param {StudyConfig | null} study
 * @param {{buttons: Record<'save' | 'copy' | 'use' | 'zip' | 'jzip' | 'copyRecruitment', HTMLButtonElement>,
 *   warnings: HTMLElement, link: HTMLInputElement, recruitment: HTMLInputElement, recruitmentHint: HTMLElement}} parts
 */
function showStudyState(study, { buttons, warnings, link, recruitment, recruitmentHint }) {
  if (!study) {
    for (const b of [buttons.copy, buttons.use, buttons.save, buttons.copyRecruitment]) b.disabled = true;
    link.value = '';
    recruitment.value = '';
    warnings.textContent = '';
    return;
  }
  const here = notRunnableHere(study);
  const exportProblem = notExportable(study);
  for (const b of [buttons.copy, buttons.use]) {
    b.disabled = Boolean(here);
    b.title = here ?? '';
  }
  buttons.save.disabled = false;
  for (const b of [buttons.zip, buttons.jzip]) {
    b.disabled = Boolean(exportProblem);
    b.title = exportProblem ?? '';
  }
  warnings.textContent = studyWarnings(study, here, exportProblem);
  link.value = studyLink(study, here);
  // Prolific's link: to where the folder will be served, else to this study's own link.
  recruitment.value = prolificLink(study.studyUrl || link.value) ?? '';
  buttons.copyRecruitment.disabled = !recruitment.value;
  recruitmentHint.textContent = t(recruitment.value ? 'study:designer.prolificHint' : 'study:designer.prolificNeedsUrl');
}

/**
 * The hidden file inputs: a study file, take files picked together (one take), a folder of takes (one per folder
 * in it, named by it). onTakesAdded(study) runs when the takes changed, with the study as it was before (from
 * studyNow, asked before the takes change the form); what the loader said is shown in `notes`.
 * @param {{analysis: AnalysisSession, takes: DesignerTake[], notes: HTMLElement,
 *   onStudyFile: (text: string, name: string) => void, studyNow: () => StudyConfig,
 *   onTakesAdded: (before: StudyConfig) => void}} p
 */
function filePickers({ analysis, takes, notes, onStudyFile, studyNow, onTakesAdded }) {
  const studyFile = el('input', { type: 'file', accept: '.json,application/json', hidden: true, name: 'study-file' });
  studyFile.addEventListener('change', async () => {
    const file = /** @type {FileList} */ (studyFile.files)[0];
    if (file) onStudyFile(await file.text(), file.name);
  });
  const takeFiles = el('input', { type: 'file', multiple: true, hidden: true, name: 'take-files' });
  const takeFolder = el('input', { type: 'file', multiple: true, hidden: true, name: 'take-folder', webkitdirectory: true });
  /** @param {HTMLInputElement} input */
  const addTakes = async (input) => {
    const files = [.../** @type {FileList} */ (input.files)];
    input.value = '';
    if (!files.length) return;
    notes.textContent = t('study:designer.reading', { files: files.length > 4 ? t('study:designer.filesN', { count: files.length }) : files.map((f) => f.name).join(', ') });
    const count = takes.length;
    const before = studyNow();
    try {
      notes.textContent = (await openTakes(analysis, files, takes)).join('\n');
    } catch (error) {
      notes.textContent = `${files[0].name}: ${messageText(errorMessage(error))}`;
    }
    if (takes.length !== count) onTakesAdded(before);
  };
  takeFiles.addEventListener('change', () => addTakes(takeFiles));
  takeFolder.addEventListener('change', () => addTakes(takeFolder));
  return { studyFile, takeFiles, takeFolder };
}

/** The settings' fields, in the order the owner meets them. */
/**
 * @param {DesignerForm['inputs']} inputs
 * @param {DesignerForm['boxes']} boxes
 * @param {DesignerForm['performerBoxes']} performerBoxes
 */
function settingsGrid(inputs, boxes, performerBoxes) {
  return el('div', { className: 'designer-grid' }, [
    field(t('study:designer.id'), inputs.id, t('study:designer.idHint')),
    textFieldset(boxes, 'title', t('study:designer.titleField')),
    field(t('study:designer.design'), inputs.design, t('study:designer.designHint')),
    textFieldset(boxes, 'question', t('study:designer.question'), t('study:designer.questionHint')),
    textFieldset(boxes, 'answerLabels.left', t('study:designer.answerLeft')),
    textFieldset(boxes, 'answerLabels.right', t('study:designer.answerRight'), t('study:designer.answerHint')),
    el('fieldset', { className: 'designer-field designer-performers' }, [el('legend', { text: t('study:designer.performers') }), ...performerBoxes.map((b) => b.label)]),
    field(t('study:designer.dimensions'), inputs.dimensions, t('study:designer.dimensionsHint')),
    field(t('study:designer.approach'), inputs.approach),
    field(t('study:designer.sequences'), inputs.sequences, t('study:designer.sequencesHint')),
    field(t('study:designer.repetitions'), inputs.repetitions, t('study:designer.repetitionsHint')),
    field(t('study:designer.playsPerTrial'), inputs.playsPerTrial),
    field(t('study:designer.seed'), inputs.seed),
    el('div', { className: 'designer-field designer-checks' }, [
      check(inputs.practice, t('study:designer.practice')), check(inputs.attentionCheck, t('study:designer.attentionCheck')),
      check(inputs.askWhatLookedAt, t('study:designer.askWhatLookedAt')), check(inputs.watchBeforeAnswer, t('study:designer.watchBeforeAnswer')),
    ]),
    textFieldset(boxes, 'consentText', t('study:designer.consent'), t('study:designer.consentHint')),
    textFieldset(boxes, 'instructionsText', t('study:designer.instructions'), t('study:designer.instructionsHint')),
    textFieldset(boxes, 'finishedText', t('study:designer.finished'), t('study:designer.finishedHint')),
    field(t('study:designer.target'), inputs.target, t('study:designer.targetHint')),
    field(t('study:designer.endpoint'), inputs.endpoint, t('study:designer.endpointHint')),
    field(t('study:designer.experimentId'), inputs.experimentId),
    field(t('study:designer.completionUrl'), inputs.completionUrl, t('study:designer.completionUrlHint')),
    field(t('study:designer.studyUrl'), inputs.studyUrl, t('study:designer.studyUrlHint')),
    el('div', { className: 'designer-field designer-checks' }, [check(inputs.kioskEnabled, t('study:designer.kiosk'))]),
    field(t('study:designer.idleSeconds'), inputs.idleSeconds),
    field(t('study:designer.pin'), inputs.pin, t('study:designer.pinHint')),
    textFieldset(boxes, 'kiosk.consentText', t('study:designer.kioskConsent'), t('study:designer.kioskConsentHint')),
  ]);
}

/**
 * @param {HTMLElement} container
 * @param {{config: StudyConfig, performers: DesignerPerformer[], onUse: (config: StudyConfig) => void, analysis: AnalysisSession,
 *   takes: DesignerTake[]}} options takes: the designer's stimulus takes (kept across re-renders by the owner view)
 */
export function renderStudyDesigner(container, options) {
  const { config, performers: demoPerformers, onUse, analysis, takes } = options;
  /** @param {StudyConfig} next */
  const rerender = (next) => renderStudyDesigner(container, { ...options, config: next });
  // A new study gets an id of its own: its rows must not mix with the demo's.
  let current = config.id === defaultStudyConfig.id ? { ...structuredClone(config), id: freshStudyId() } : structuredClone(config);
  const usesFiles = takes.length > 0;
  // Takes of a loaded folder come as files only: their stimuli can be precomputed after opening them again.
  const canPrecompute = usesFiles && takes.every((take) => take.positions);
  const precompute = { possible: canPrecompute, checked: canPrecompute && (current.stimuli.source === 'file' ? Boolean(current.stimuli.precomputed) : PRECOMPUTE_BY_DEFAULT) };
  const performers = usesFiles ? takes.map((take, index) => ({ index, name: take.name })) : demoPerformers;
  const inputs = settingInputs(current, precompute);
  const boxes = studyTextBoxes(current);
  const performerBoxes = performerChoices(performers, current);
  const form = { inputs, boxes, performerBoxes, performers, takes };
  const read = () => readForm({ ...form, current });

  const errors = el('pre', { className: 'designer-errors', role: 'alert' });
  const warnings = el('p', { className: 'designer-warnings', role: 'status' });
  const notes = el('pre', { className: 'designer-notes', role: 'status' });
  const link = el('input', { type: 'text', readOnly: true, className: 'designer-link', name: 'link' });
  const recruitment = el('input', { type: 'text', readOnly: true, className: 'designer-link', name: 'prolific-link' });
  const recruitmentHint = el('span', { className: 'designer-hint' });
  /** @param {HTMLInputElement} input */
  const copyText = (input) => navigator.clipboard?.writeText(input.value).catch(() => input.select());
  const save = button(t('study:designer.save'), () => validate() && downloadText(`${JSON.stringify(compactStudyConfig(current), null, 2)}\n`, `${current.id}.study.json`, 'application/json'));
  const copy = button(t('study:designer.copyLink'), () => validate() && copyText(link));
  const use = button(t('study:designer.use'), () => validate() && onUse(current), 'study-primary');
  const zip = button(t('study:designer.downloadFolder'), () => validate() && exportFolder(analysis, current, takes, false, notes), 'study-primary');
  const jzip = button(t('study:designer.downloadJatos'), () => validate() && exportFolder(analysis, current, takes, true, notes));
  const copyRecruitment = button(t('study:designer.copyProlific'), () => validate() && recruitment.value && copyText(recruitment));

  const buttons = { save, copy, use, zip, jzip, copyRecruitment };
  // Checks the form; shows the errors, or what the study allows. False when the study is wrong.
  const validate = () => {
    // (field() puts every input in its label)
    /** @type {HTMLLabelElement} */ (inputs.endpoint.closest('label')).hidden = inputs.target.value !== 'post';
    /** @type {HTMLLabelElement} */ (inputs.experimentId.closest('label')).hidden = inputs.target.value !== 'datapipe';
    const result = parseStudyConfig(read(), { performerCount: performers.length });
    errors.textContent = result.ok ? '' : describeConfigErrors(result.errors);
    if (result.ok) current = /** @type {StudyConfig} */ (result.config);
    showStudyState(result.ok ? current : null, { buttons, warnings, link, recruitment, recruitmentHint });
    return result.ok;
  };
  /** @type {(text: string, name: string) => void} */
  const load = (text, name) => {
    const result = parseStudyJson(text, { performerCount: performers.length });
    if (!result.ok) {
      errors.textContent = `${name}:\n${describeConfigErrors(result.errors)}`;
      return;
    }
    rerender(/** @type {StudyConfig} */ (/** @type {{config: unknown}} */ (result).config));
  };

  const pickers = filePickers({
    analysis, takes, notes, onStudyFile: load,
    studyNow: () => (validate() ? current : config),
    onTakesAdded(before) {
      const precomputed = before.stimuli.source === 'file' ? before.stimuli.precomputed : PRECOMPUTE_BY_DEFAULT;
      // fileStimuli's source is 'file' (study-folder.js infers it as a string)
      rerender({ ...before, stimuli: /** @type {StudyConfig['stimuli']} */ (fileStimuli(takes, undefined, Boolean(precomputed))) });
    },
  });
  const takeList = takeListView(takes, {
    rename(i, name) {
      if (name && name !== takes[i].name) takes[i].name = takeName(name, '', takes.filter((_, j) => j !== i).map((take) => take.name));
      rerender(current);
    },
    remove(i) {
      takes.splice(i, 1);
      rerender({ ...current, stimuli: takes.length ? current.stimuli : { source: 'demo', demoOptions: {} } });
    },
  });

  const root = el('form', { className: 'designer' });
  root.addEventListener('submit', (event) => event.preventDefault());
  root.append(
    el('fieldset', { className: 'designer-field designer-stimuli' }, [
      el('legend', { text: t('study:designer.stimuli') }),
      el('p', { className: 'designer-hint', text: t(usesFiles ? 'study:designer.yourTakes' : 'study:designer.demoTakes') }),
      takeList,
      el('div', { className: 'designer-actions' }, [button(t('study:designer.openTake'), () => pickers.takeFiles.click()),
        button(t('study:designer.openFolder'), () => pickers.takeFolder.click()), pickers.takeFiles, pickers.takeFolder]),
      el('span', { className: 'designer-hint', text: t('study:designer.openFolderHint') }),
      ...(usesFiles ? [check(inputs.precompute, t('study:designer.precompute')), el('span', { className: 'designer-hint',
        text: t(canPrecompute ? 'study:designer.precomputeHint' : 'study:designer.precomputeReopen') })] : []),
    ]),
    settingsGrid(inputs, boxes, performerBoxes),
    errors, warnings,
    el('div', { className: 'designer-actions' }, [zip, jzip, save, button(t('study:designer.load'), () => pickers.studyFile.click()), copy, use, pickers.studyFile]),
    notes,
    el('label', { className: 'designer-field' }, [el('span', { className: 'designer-label', text: t('study:designer.prolificLink') }),
      el('div', { className: 'designer-copy' }, [recruitment, copyRecruitment]), recruitmentHint]),
    field(t('study:designer.link'), link, t('study:designer.linkHint')),
  );
  root.addEventListener('input', validate);
  root.addEventListener('change', validate);
  container.replaceChildren(root);
  validate();
  // A language switch redraws the designer in the new language with what is typed so far.
  stopRedrawing?.();
  // (after the switch has told every listener: the redrawn designer adds a listener of its own)
  stopRedrawing = onLanguageChanged(() => queueMicrotask(() => {
    if (root.isConnected) rerender(validate() ? current : { ...current, ...read() });
  }));
}
