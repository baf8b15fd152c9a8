// The study designer (owner view): the stimulus takes (the researcher's own files, or the demo), performers,
// dimensions, approach, sequences, repetitions, seed, consent and instructions, where the answers go, the
// completion URL, kiosk settings; every change checked against the schema with its messages shown. A study
// is saved as a JSON file, carried in a link, or downloaded as a study folder (.zip) or JATOS archive (.jzip).
import { CoreMessage } from '../core/messages.js';
import { download, downloadText } from '../export/download.js';
import { LANGUAGE_NAMES } from '../i18n/catalogues.js';
import { onLanguageChanged, t } from '../i18n/i18n.js';
import { writeStimuli } from './precomputed-stimuli.js';
import { collectionOf, compactStudyConfig, describeConfigErrors, encodeStudyHash, fieldAt, parseStudyConfig, parseStudyJson } from './study-config.js';
import { targetBlockedBy, targetOrigin } from './study-csp.js';
import { fileStimuli, jatosArchive, studyFolderFiles, zipFolder } from './study-folder.js';
import { openStudyTake } from './study-take-loader.js';
import { STIMULUS_KEYPOSES } from './study-stimuli.js';

const el = (tag, props = {}, children = []) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === 'text') e.textContent = v;
    else if (k === 'dataset') Object.assign(e.dataset, v);
    else e[k] = v;
  }
  e.append(...children);
  return e;
};

const field = (label, input, hint) => el('label', { className: 'designer-field' }, [
  el('span', { className: 'designer-label', text: label }), input, ...(hint ? [el('span', { className: 'designer-hint', text: hint })] : []),
]);
const check = (input, label) => el('label', { className: 'designer-check' }, [input, document.createTextNode(label)]);

const numberList = (text) => text.split(/[\s,]+/).filter(Boolean).map(Number);

// What Prolific fills in for each participant, written the way Prolific asks for it.
const PROLIFIC_PARAMETERS = '?PROLIFIC_PID={{%PROLIFIC_PID%}}&STUDY_ID={{%STUDY_ID%}}&SESSION_ID={{%SESSION_ID%}}';

// A study text as the designer edits it: one box per language. Only English given: a plain string (what older
// studies have, shown in every language); otherwise one text per language.
const EDITED_LANGUAGES = ['en', 'ja'];
const textsOf = (value) => (typeof value === 'string' ? { en: value } : value ?? {});
function textFromBoxes(boxes) {
  const given = Object.fromEntries(EDITED_LANGUAGES.map((code) => [code, boxes[code].value.trim()]).filter(([, text]) => text));
  const codes = Object.keys(given);
  if (!codes.length) return undefined;
  return codes.length === 1 && codes[0] === 'en' ? given.en : given;
}

// The designer on screen redraws itself on a language switch; a new one replaces the old one's listener.
let stopRedrawing = null;
const isLoopback = (url) => ['127.0.0.1', 'localhost', '[::1]'].includes(new URL(url).hostname);

/** The takes of a study loaded from a folder, as designer takes whose files are fetched from that folder. */
export function folderTakes(config, baseUrl) {
  return (config.stimuli.takes ?? []).map((t) => {
    const ref = (path) => (path ? { name: path.split('/').pop(), url: new URL(path, baseUrl).href } : undefined);
    return { name: t.name, keyposeFrames: t.keyposeFrames ?? [], musicStartS: t.musicStartS ?? 0, files: { motion: ref(t.file), ...(t.music ? { music: ref(t.music) } : {}), ...(t.companion ? { companion: ref(t.companion) } : {}) } };
  });
}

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
 */
async function stimuliOfTakes(core, study, takes) {
  const list = study.stimuli.performers ?? takes.map((_, i) => i);
  const chosen = list.map((i) => takes[i]);
  if (!chosen.every((t) => t.positions)) return null;
  const lowDim = await core.call(CoreMessage.LOW_DIM, {
    takes: chosen.map((t) => ({ positions: t.positions, fps: t.fps, keyposeFrames: Int32Array.from(t.keyposeFrames),
      excerptKeyposes: STIMULUS_KEYPOSES })),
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

/**
 * @param {HTMLElement} container
 * @param {{config: object, performers: {index: number, name: string}[], onUse: (config: object) => void, core,
 *   takes: object[]}} options takes: the designer's stimulus takes (kept across re-renders by the owner view)
 */
export function renderStudyDesigner(container, options) {
  const { config, performers: demoPerformers, onUse, core, takes } = options;
  const rerender = (next) => renderStudyDesigner(container, { ...options, config: next });
  let current = structuredClone(config);
  const usesFiles = takes.length > 0;
  // Takes of a loaded folder come as files only: their stimuli can be precomputed after opening them again.
  const canPrecompute = usesFiles && takes.every((t) => t.positions);
  const precomputeChecked = canPrecompute && (current.stimuli.source === 'file' ? Boolean(current.stimuli.precomputed) : PRECOMPUTE_BY_DEFAULT);
  const performers = usesFiles ? takes.map((t, index) => ({ index, name: t.name })) : demoPerformers;
  const collection = collectionOf(current);
  const inputs = {
    id: el('input', { type: 'text', value: current.id, name: 'id', spellcheck: false }),
    dimensions: el('input', { type: 'text', value: current.dimensions.join(', '), name: 'dimensions' }),
    approach: el('select', { name: 'approach' }, [el('option', { value: '1', text: t('study:designer.approach1') }), el('option', { value: '2', text: t('study:designer.approach2') })]),
    sequences: el('input', { type: 'number', min: 1, value: current.sequences ?? '', name: 'sequences', placeholder: t('study:designer.all') }),
    repetitions: el('input', { type: 'number', min: 1, max: 10, value: current.repetitions, name: 'repetitions' }),
    playsPerTrial: el('input', { type: 'number', min: 1, max: 10, value: current.playsPerTrial, name: 'playsPerTrial' }),
    seed: el('input', { type: 'number', min: 0, value: current.seed, name: 'seed' }),
    practice: el('input', { type: 'checkbox', checked: current.practice, name: 'practice' }),
    attentionCheck: el('input', { type: 'checkbox', checked: current.attentionCheck, name: 'attentionCheck' }),
    askWhatLookedAt: el('input', { type: 'checkbox', checked: current.askWhatLookedAt, name: 'askWhatLookedAt' }),
    watchBeforeAnswer: el('input', { type: 'checkbox', checked: current.watchBeforeAnswer, name: 'watchBeforeAnswer' }),
    precompute: el('input', { type: 'checkbox', checked: precomputeChecked, disabled: !canPrecompute, name: 'precompute' }),
    completionUrl: el('input', { type: 'url', value: current.completionUrl, name: 'completionUrl', placeholder: 'https://app.prolific.com/submissions/complete?cc=…' }),
    target: el('select', { name: 'target' }, [
      el('option', { value: 'browser', text: t('study:designer.targetBrowser') }), el('option', { value: 'post', text: t('study:designer.targetPost') }),
      el('option', { value: 'jatos', text: 'JATOS' }), el('option', { value: 'datapipe', text: t('study:designer.targetDataPipe') })]),
    endpoint: el('input', { type: 'url', value: collection.endpoint, name: 'endpoint', placeholder: 'https://your.server/collect' }),
    experimentId: el('input', { type: 'text', value: collection.experimentId, name: 'experimentId', placeholder: t('study:designer.experimentIdPlaceholder'), spellcheck: false }),
    kioskEnabled: el('input', { type: 'checkbox', checked: current.kiosk.enabled, name: 'kioskEnabled' }),
    idleSeconds: el('input', { type: 'number', min: 10, value: current.kiosk.idleSeconds, name: 'idleSeconds' }),
    pin: el('input', { type: 'text', inputMode: 'numeric', value: current.kiosk.pin, name: 'pin' }),
  };
  // Each study text, one box per language; the English box keeps the field's name (older e2e and habits).
  const textBoxes = {};
  for (const [path, name, long, builtIn] of [['title', 'title', false, 'builtInTitle'], ['consentText', 'consentText', true, 'builtInText'],
    ['instructionsText', 'instructionsText', true, 'builtInText'], ['finishedText', 'finishedText', true, 'noText'],
    ['kiosk.consentText', 'kioskConsentText', true, 'builtInVisitorConsent']]) {
    const given = textsOf(fieldAt(current, path));
    textBoxes[path] = Object.fromEntries(EDITED_LANGUAGES.map((code) => [code, el(long ? 'textarea' : 'input', {
      ...(long ? { rows: 4 } : { type: 'text' }), value: given[code] ?? '', name: code === 'en' ? name : `${name}-${code}`, lang: code,
      placeholder: t(code === 'en' ? `study:designer.${builtIn}` : 'study:designer.englishShown'),
    })]));
  }
  const textField = (path, label, hint) => el('fieldset', { className: 'designer-field designer-texts' }, [
    el('legend', { text: label }),
    ...EDITED_LANGUAGES.map((code) => el('label', { className: 'designer-text' }, [el('span', { className: 'designer-hint', text: LANGUAGE_NAMES[code] }), textBoxes[path][code]])),
    ...(hint ? [el('span', { className: 'designer-hint', text: hint })] : []),
  ]);
  inputs.approach.value = String(current.approach);
  inputs.target.value = collection.target;
  const chosen = new Set(current.stimuli.performers ?? performers.map((p) => p.index));
  const performerBoxes = performers.map((p) => {
    const box = el('input', { type: 'checkbox', checked: chosen.has(p.index), value: String(p.index), name: 'performer' });
    const label = check(box, p.name);
    label.translate = false;  // a performer's name, as the take or the demo gives it
    return { p, box, label };
  });

  const errors = el('pre', { className: 'designer-errors', role: 'alert' });
  const warnings = el('p', { className: 'designer-warnings', role: 'status' });
  const notes = el('pre', { className: 'designer-notes', role: 'status' });
  const link = el('input', { type: 'text', readOnly: true, className: 'designer-link', name: 'link' });
  const read = () => {
    const optionalInt = (input) => (input.value === '' ? undefined : Number(input.value));
    const selected = performerBoxes.filter((b) => b.box.checked).map((b) => b.p.index);
    const subset = selected.length === performers.length ? undefined : selected;
    const target = inputs.target.value;
    const value = {
      ...current,
      id: inputs.id.value.trim(), title: textFromBoxes(textBoxes.title),
      stimuli: usesFiles ? fileStimuli(takes, subset, inputs.precompute.checked) : { ...current.stimuli, performers: subset },
      dimensions: numberList(inputs.dimensions.value), approach: Number(inputs.approach.value),
      sequences: optionalInt(inputs.sequences), repetitions: optionalInt(inputs.repetitions), playsPerTrial: optionalInt(inputs.playsPerTrial),
      seed: optionalInt(inputs.seed), practice: inputs.practice.checked, attentionCheck: inputs.attentionCheck.checked,
      askWhatLookedAt: inputs.askWhatLookedAt.checked, watchBeforeAnswer: inputs.watchBeforeAnswer.checked,
      consentText: textFromBoxes(textBoxes.consentText), instructionsText: textFromBoxes(textBoxes.instructionsText),
      finishedText: textFromBoxes(textBoxes.finishedText),
      completionUrl: inputs.completionUrl.value.trim(), postEndpoint: '',
      collection: { target, endpoint: target === 'post' ? inputs.endpoint.value.trim() : '', experimentId: target === 'datapipe' ? inputs.experimentId.value.trim() : '' },
      kiosk: { enabled: inputs.kioskEnabled.checked, idleSeconds: optionalInt(inputs.idleSeconds), pin: inputs.pin.value.trim(),
        consentText: textFromBoxes(textBoxes['kiosk.consentText']) },
    };
    if (!value.stimuli.performers) delete value.stimuli.performers;
    if (!value.kiosk.consentText) delete value.kiosk.consentText;
    for (const k of Object.keys(value)) if (value[k] === undefined) delete value[k];
    return value;
  };
  // Why this page cannot run the study itself (from a link or "use on this device"), or null.
  const notRunnableHere = (study) => {
    if (study.stimuli.source === 'file') return t('study:designer.runsFromFolder');
    return targetBlockedBy(collectionOf(study), location.origin);
  };
  // Why the exported folder could not deliver, or null: its policy allows the target's origin, but an
  // https page may not send to plain http.
  const notExportable = (study) => {
    const c = collectionOf(study);
    if (c.target === 'post' && new URL(c.endpoint).protocol === 'http:' && !isLoopback(c.endpoint)) {
      return t('study:designer.postMustBeHttps', { origin: new URL(c.endpoint).origin });
    }
    return null;
  };
  const validate = () => {
    inputs.endpoint.closest('label').hidden = inputs.target.value !== 'post';
    inputs.experimentId.closest('label').hidden = inputs.target.value !== 'datapipe';
    const result = parseStudyConfig(read(), { performerCount: performers.length });
    errors.textContent = result.ok ? '' : describeConfigErrors(result.errors);
    if (!result.ok) {
      for (const b of [...runButtons, ...saveButtons]) b.disabled = true;
      link.value = '';
      warnings.textContent = '';
      return false;
    }
    current = result.config;
    const c = collectionOf(current);
    const here = notRunnableHere(current);
    const exportProblem = notExportable(current);
    for (const b of runButtons) {
      b.disabled = Boolean(here);
      b.title = here ?? '';
    }
    for (const b of saveButtons) b.disabled = false;
    for (const b of folderButtons) {
      b.disabled = Boolean(exportProblem);
      b.title = exportProblem ?? '';
    }
    const told = [];
    if (current.completionUrl && c.target === 'browser') {
      told.push(t('study:designer.warnGoNowhere'));
    }
    if (here) told.push(t('study:designer.linkOff', { reason: here }));
    if (exportProblem) told.push(t('study:designer.folderOff', { reason: exportProblem }));
    if (targetOrigin(c)) told.push(t('study:designer.policyAllows', { origin: targetOrigin(c) }));
    warnings.textContent = told.join(' ');
    const url = new URL(location.href);
    url.search = current.kiosk.enabled ? '?kiosk=1' : '';
    url.hash = encodeStudyHash(current);
    link.value = here ? '' : url.href;
    return true;
  };
  const load = (text, name) => {
    const result = parseStudyJson(text, { performerCount: performers.length });
    if (!result.ok) {
      errors.textContent = `${name}:\n${describeConfigErrors(result.errors)}`;
      return;
    }
    rerender(result.config);
  };

  const fileInput = el('input', { type: 'file', accept: '.json,application/json', hidden: true, name: 'study-file' });
  fileInput.addEventListener('change', async () => {
    const file = fileInput.files[0];
    if (file) load(await file.text(), file.name);
  });
  const takeInput = el('input', { type: 'file', multiple: true, hidden: true, name: 'take-files' });
  takeInput.addEventListener('change', async () => {
    const files = [...takeInput.files];
    if (!files.length) return;
    notes.textContent = t('study:designer.reading', { files: files.map((f) => f.name).join(', ') });
    try {
      const { take, messages } = await openStudyTake(core, files);
      notes.textContent = messages.map((m) => m.text).join('\n');
      if (!take) return;
      const before = validate() ? current : config;
      takes.push(take);
      const precompute = before.stimuli.source === 'file' ? before.stimuli.precomputed : PRECOMPUTE_BY_DEFAULT;
      rerender({ ...before, stimuli: fileStimuli(takes, undefined, Boolean(precompute)) });
    } catch (error) {
      notes.textContent = `${files[0].name}: ${error.message}`;
    }
  });
  const button = (text, onClick, className = '') => {
    const b = el('button', { type: 'button', text, className });
    b.addEventListener('click', onClick);
    return b;
  };
  const save = button(t('study:designer.save'), () => validate() && downloadText(`${JSON.stringify(compactStudyConfig(current), null, 2)}\n`, `${current.id}.study.json`, 'application/json'));
  const open = button(t('study:designer.load'), () => fileInput.click());
  const copy = button(t('study:designer.copyLink'), () => validate() && navigator.clipboard?.writeText(link.value).catch(() => link.select()));
  const use = button(t('study:designer.use'), () => validate() && onUse(current), 'study-primary');
  const exportFolder = async (jatos) => {
    if (!validate()) return;
    const study = jatos ? { ...current, collection: { target: 'jatos', endpoint: '', experimentId: '' }, postEndpoint: '' } : current;
    notes.textContent = t('study:designer.checking');
    try {
      const made = takes.length ? await stimuliOfTakes(core, study, takes) : null;
      if (made?.problem) {
        notes.textContent = t('study:designer.notMade', { reason: made.problem });
        return;
      }
      notes.textContent = t('study:designer.assembling');
      if (study.stimuli.precomputed && !made?.stimuli) throw new Error(t('study:designer.precomputeNeedsTakes'));
      const stimuli = study.stimuli.precomputed ? writeStimuli(made.stimuli) : undefined;
      const files = await studyFolderFiles({ config: study, takes, readFile, appFiles: await builtAppFiles(), stimuli });
      const bytes = jatos ? jatosArchive(files, study) : zipFolder(files);
      download(new Blob([bytes], { type: 'application/zip' }), `${study.id}${jatos ? '.jzip' : '-study-folder.zip'}`);
      notes.textContent = t(jatos ? 'study:designer.madeJatos' : 'study:designer.madeFolder', { files: files.size, mb: (bytes.length / 1e6).toFixed(1) });
    } catch (error) {
      notes.textContent = t('study:designer.couldNotMake', { reason: error.message });
    }
  };
  const zip = button(t('study:designer.downloadFolder'), () => exportFolder(false), 'study-primary');
  const jzip = button(t('study:designer.downloadJatos'), () => exportFolder(true));
  const runButtons = [copy, use];
  const saveButtons = [save];
  const folderButtons = [zip, jzip];

  const takeList = el('ol', { className: 'designer-takes' }, takes.map((take, i) => {
    const name = el('input', { type: 'text', value: take.name, name: `take-name-${i}`, spellcheck: false });
    name.addEventListener('change', () => {
      take.name = name.value.trim() || take.name;
      rerender(current);
    });
    const remove = button(t('study:designer.remove'), () => {
      takes.splice(i, 1);
      rerender({ ...current, stimuli: takes.length ? current.stimuli : { source: 'demo', demoOptions: {} } });
    });
    const files = el('span', { className: 'designer-hint', text: `${take.files.motion.name}${take.files.music ? ` + ${take.files.music.name}` : ''}`, translate: false });
    const info = t('study:designer.takeInfo', { frames: take.frameCount ?? '?', fps: take.fps ?? '?', keyposes: take.keyposeFrames.length });
    return el('li', { className: 'designer-take' }, [name, files, el('span', { className: 'designer-hint', text: info }), remove]);
  }));

  const root = el('form', { className: 'designer' });
  root.addEventListener('submit', (event) => event.preventDefault());
  root.append(
    el('fieldset', { className: 'designer-field designer-stimuli' }, [
      el('legend', { text: t('study:designer.stimuli') }),
      el('p', { className: 'designer-hint', text: t(usesFiles ? 'study:designer.yourTakes' : 'study:designer.demoTakes') }),
      takeList,
      button(t('study:designer.openTake'), () => takeInput.click()), takeInput,
      ...(usesFiles ? [check(inputs.precompute, t('study:designer.precompute')), el('span', { className: 'designer-hint',
        text: t(canPrecompute ? 'study:designer.precomputeHint' : 'study:designer.precomputeReopen') })] : []),
    ]),
    el('div', { className: 'designer-grid' }, [
      field(t('study:designer.id'), inputs.id, t('study:designer.idHint')),
      textField('title', t('study:designer.titleField')),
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
      textField('consentText', t('study:designer.consent'), t('study:designer.consentHint')),
      textField('instructionsText', t('study:designer.instructions'), t('study:designer.instructionsHint')),
      textField('finishedText', t('study:designer.finished'), t('study:designer.finishedHint')),
      field(t('study:designer.target'), inputs.target, t('study:designer.targetHint')),
      field(t('study:designer.endpoint'), inputs.endpoint, t('study:designer.endpointHint')),
      field(t('study:designer.experimentId'), inputs.experimentId),
      field(t('study:designer.completionUrl'), inputs.completionUrl, t('study:designer.completionUrlHint')),
      el('div', { className: 'designer-field designer-checks' }, [check(inputs.kioskEnabled, t('study:designer.kiosk'))]),
      field(t('study:designer.idleSeconds'), inputs.idleSeconds),
      field(t('study:designer.pin'), inputs.pin, t('study:designer.pinHint')),
      textField('kiosk.consentText', t('study:designer.kioskConsent'), t('study:designer.kioskConsentHint')),
    ]),
    errors, warnings,
    el('div', { className: 'designer-actions' }, [zip, jzip, save, open, copy, use, fileInput]),
    notes,
    field(t('study:designer.link'), link, t('study:designer.linkHint', { parameters: PROLIFIC_PARAMETERS })),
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
