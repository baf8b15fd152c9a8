// The study designer (owner view): the stimulus takes (the researcher's own files, or the demo), performers,
// dimensions, approach, sequences, repetitions, seed, consent and instructions, where the answers go, the
// completion URL, kiosk settings; every change checked against the schema with its messages shown. A study
// is saved as a JSON file, carried in a link, or downloaded as a study folder (.zip) or JATOS archive (.jzip).
import { CoreMessage } from '../core/messages.js';
import { download, downloadText } from '../export/download.js';
import { writeStimuli } from './precomputed-stimuli.js';
import { collectionOf, compactStudyConfig, describeConfigErrors, encodeStudyHash, parseStudyConfig, parseStudyJson } from './study-config.js';
import { targetBlockedBy, targetOrigin } from './study-csp.js';
import { fileStimuli, jatosArchive, studyFolderFiles, zipFolder } from './study-folder.js';
import { openStudyTake } from './study-take-loader.js';
import { stimulusCycle } from './study-stimuli.js';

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
  if (!response.ok) throw new Error(`${file.url} could not be loaded (${response.status})`);
  return new Uint8Array(await response.arrayBuffer());
}

/** The built study page's files, as listed by the build (vite.config.js writes study-app-files.json). */
async function builtAppFiles() {
  const list = await fetch('study-app-files.json', { cache: 'no-cache' });
  if (!list.ok) throw new Error('the study folder holds the built study page: run `npm run build` and open the built study.html');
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
      cycle: stimulusCycle(t.positions, t.keyposeFrames) })),
    dims: Int32Array.from(study.dimensions), approach: study.approach,
  });
  const wrong = study.dimensions.find((d, i) => lowDim.dims[i] !== d);
  if (wrong !== undefined) return { problem: `dimensions asks for ${wrong}, but the eigen prototypes of these takes have only ${lowDim.maxDims}: choose at most ${lowDim.maxDims} (or add takes)` };
  const stimuli = {
    dimensions: study.dimensions, approach: study.approach,
    takes: lowDim.takes.map((t, i) => ({ index: list[i], name: chosen[i].name, fps: t.fps, original: t.original, keypose: t.keypose, uniform: t.uniform })),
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
    title: el('input', { type: 'text', value: current.title, name: 'title' }),
    dimensions: el('input', { type: 'text', value: current.dimensions.join(', '), name: 'dimensions' }),
    approach: el('select', { name: 'approach' }, [el('option', { value: '1', text: '1 — one prototype over whole poses' }), el('option', { value: '2', text: '2 — one prototype per axis' })]),
    sequences: el('input', { type: 'number', min: 1, value: current.sequences ?? '', name: 'sequences', placeholder: 'all' }),
    repetitions: el('input', { type: 'number', min: 1, max: 10, value: current.repetitions, name: 'repetitions' }),
    playsPerTrial: el('input', { type: 'number', min: 1, max: 10, value: current.playsPerTrial, name: 'playsPerTrial' }),
    seed: el('input', { type: 'number', min: 0, value: current.seed, name: 'seed' }),
    practice: el('input', { type: 'checkbox', checked: current.practice, name: 'practice' }),
    attentionCheck: el('input', { type: 'checkbox', checked: current.attentionCheck, name: 'attentionCheck' }),
    askWhatLookedAt: el('input', { type: 'checkbox', checked: current.askWhatLookedAt, name: 'askWhatLookedAt' }),
    watchBeforeAnswer: el('input', { type: 'checkbox', checked: current.watchBeforeAnswer, name: 'watchBeforeAnswer' }),
    precompute: el('input', { type: 'checkbox', checked: precomputeChecked, disabled: !canPrecompute, name: 'precompute' }),
    consentText: el('textarea', { value: current.consentText ?? '', name: 'consentText', rows: 4, placeholder: 'Empty: the built-in consent text' }),
    instructionsText: el('textarea', { value: current.instructionsText ?? '', name: 'instructionsText', rows: 4, placeholder: 'Empty: the built-in instructions' }),
    completionUrl: el('input', { type: 'url', value: current.completionUrl, name: 'completionUrl', placeholder: 'https://app.prolific.com/submissions/complete?cc=…' }),
    target: el('select', { name: 'target' }, [
      el('option', { value: 'browser', text: 'Only this browser (lab, kiosk)' }), el('option', { value: 'post', text: 'POST endpoint (your server)' }),
      el('option', { value: 'jatos', text: 'JATOS' }), el('option', { value: 'datapipe', text: 'DataPipe (OSF)' })]),
    endpoint: el('input', { type: 'url', value: collection.endpoint, name: 'endpoint', placeholder: 'https://your.server/collect' }),
    experimentId: el('input', { type: 'text', value: collection.experimentId, name: 'experimentId', placeholder: 'DataPipe experiment id', spellcheck: false }),
    kioskEnabled: el('input', { type: 'checkbox', checked: current.kiosk.enabled, name: 'kioskEnabled' }),
    idleSeconds: el('input', { type: 'number', min: 10, value: current.kiosk.idleSeconds, name: 'idleSeconds' }),
    pin: el('input', { type: 'text', inputMode: 'numeric', value: current.kiosk.pin, name: 'pin' }),
  };
  inputs.approach.value = String(current.approach);
  inputs.target.value = collection.target;
  const chosen = new Set(current.stimuli.performers ?? performers.map((p) => p.index));
  const performerBoxes = performers.map((p) => {
    const box = el('input', { type: 'checkbox', checked: chosen.has(p.index), value: String(p.index), name: 'performer' });
    return { p, box, label: check(box, p.name) };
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
      id: inputs.id.value.trim(), title: inputs.title.value,
      stimuli: usesFiles ? fileStimuli(takes, subset, inputs.precompute.checked) : { ...current.stimuli, performers: subset },
      dimensions: numberList(inputs.dimensions.value), approach: Number(inputs.approach.value),
      sequences: optionalInt(inputs.sequences), repetitions: optionalInt(inputs.repetitions), playsPerTrial: optionalInt(inputs.playsPerTrial),
      seed: optionalInt(inputs.seed), practice: inputs.practice.checked, attentionCheck: inputs.attentionCheck.checked,
      askWhatLookedAt: inputs.askWhatLookedAt.checked, watchBeforeAnswer: inputs.watchBeforeAnswer.checked,
      consentText: inputs.consentText.value.trim() || undefined, instructionsText: inputs.instructionsText.value.trim() || undefined,
      completionUrl: inputs.completionUrl.value.trim(), postEndpoint: '',
      collection: { target, endpoint: target === 'post' ? inputs.endpoint.value.trim() : '', experimentId: target === 'datapipe' ? inputs.experimentId.value.trim() : '' },
      kiosk: { enabled: inputs.kioskEnabled.checked, idleSeconds: optionalInt(inputs.idleSeconds), pin: inputs.pin.value.trim() },
    };
    if (!value.stimuli.performers) delete value.stimuli.performers;
    for (const k of Object.keys(value)) if (value[k] === undefined) delete value[k];
    return value;
  };
  // Why this page cannot run the study itself (from a link or "use on this device"), or null.
  const notRunnableHere = (study) => {
    if (study.stimuli.source === 'file') return 'a study of your own takes runs from its study folder: download it and put it on a web server';
    return targetBlockedBy(collectionOf(study), location.origin);
  };
  // Why the exported folder could not deliver, or null: its policy allows the target's origin, but an
  // https page may not send to plain http.
  const notExportable = (study) => {
    const c = collectionOf(study);
    if (c.target === 'post' && new URL(c.endpoint).protocol === 'http:' && !isLoopback(c.endpoint)) {
      return `the POST endpoint must be https (a page served over https may not send to ${new URL(c.endpoint).origin})`;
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
      told.push('Warning: a completion URL is set but the answers go nowhere: they stay in each participant\'s browser. Choose where they go (POST, JATOS or DataPipe).');
    }
    if (here) told.push(`Link and "use on this device" are off: ${here}.`);
    if (exportProblem) told.push(`The study folder is off: ${exportProblem}.`);
    if (targetOrigin(c)) told.push(`The exported study.html allows sending to ${targetOrigin(c)} only (its Content-Security-Policy).`);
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
    notes.textContent = `Reading ${files.map((f) => f.name).join(', ')}…`;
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
  const save = button('Save study file', () => validate() && downloadText(`${JSON.stringify(compactStudyConfig(current), null, 2)}\n`, `${current.id}.study.json`, 'application/json'));
  const open = button('Load study file…', () => fileInput.click());
  const copy = button('Copy link', () => validate() && navigator.clipboard?.writeText(link.value).catch(() => link.select()));
  const use = button('Use this study on this device', () => validate() && onUse(current), 'study-primary');
  const exportFolder = async (jatos) => {
    if (!validate()) return;
    const study = jatos ? { ...current, collection: { target: 'jatos', endpoint: '', experimentId: '' }, postEndpoint: '' } : current;
    notes.textContent = 'Checking the stimuli…';
    try {
      const made = takes.length ? await stimuliOfTakes(core, study, takes) : null;
      if (made?.problem) {
        notes.textContent = `The study folder was not made: ${made.problem}.`;
        return;
      }
      notes.textContent = 'Putting the study folder together…';
      if (study.stimuli.precomputed && !made?.stimuli) throw new Error('the stimuli can be precomputed only from takes opened here');
      const stimuli = study.stimuli.precomputed ? writeStimuli(made.stimuli) : undefined;
      const files = await studyFolderFiles({ config: study, takes, readFile, appFiles: await builtAppFiles(), stimuli });
      const bytes = jatos ? jatosArchive(files, study) : zipFolder(files);
      download(new Blob([bytes], { type: 'application/zip' }), `${study.id}${jatos ? '.jzip' : '-study-folder.zip'}`);
      notes.textContent = `${jatos ? 'JATOS study archive' : 'Study folder'}: ${files.size} files, ${(bytes.length / 1e6).toFixed(1)} MB.`;
    } catch (error) {
      notes.textContent = `The study folder could not be made: ${error.message}`;
    }
  };
  const zip = button('Download study folder (.zip)', () => exportFolder(false), 'study-primary');
  const jzip = button('Download for JATOS (.jzip)', () => exportFolder(true));
  const runButtons = [copy, use];
  const saveButtons = [save];
  const folderButtons = [zip, jzip];

  const takeList = el('ol', { className: 'designer-takes' }, takes.map((t, i) => {
    const name = el('input', { type: 'text', value: t.name, name: `take-name-${i}`, spellcheck: false });
    name.addEventListener('change', () => {
      t.name = name.value.trim() || t.name;
      rerender(current);
    });
    const remove = button('Remove', () => {
      takes.splice(i, 1);
      rerender({ ...current, stimuli: takes.length ? current.stimuli : { source: 'demo', demoOptions: {} } });
    });
    const info = `${t.files.motion.name}${t.files.music ? ` + ${t.files.music.name}` : ''} · ${t.frameCount ?? '?'} frames at ${t.fps ?? '?'} fps · ${t.keyposeFrames.length} keyposes`;
    return el('li', { className: 'designer-take' }, [name, el('span', { className: 'designer-hint', text: info }), remove]);
  }));

  const root = el('form', { className: 'designer' });
  root.addEventListener('submit', (event) => event.preventDefault());
  root.append(
    el('fieldset', { className: 'designer-field designer-stimuli' }, [
      el('legend', { text: 'Stimuli' }),
      el('p', { className: 'designer-hint', text: usesFiles ? 'Your takes (the study folder ships these files; the names are recorded as stimulus_take):' : 'The built-in demo dancers. Open your own takes (C3D, TRC, BVH, ASF+AMC, skeleton JSON; with the music and, for dance-with-melody, its config.json) to use them instead.' }),
      takeList,
      button('Open a take…', () => takeInput.click()), takeInput,
      ...(usesFiles ? [check(inputs.precompute, 'Precompute the stimuli into the folder'), el('span', { className: 'designer-hint', text: canPrecompute
        ? 'The core makes the reconstructions now (stimuli.bin); participants load them instead of the take files and are ready sooner'
        : 'Open these takes again to precompute their stimuli; as they are, participants\' browsers prepare them from the take files' })] : []),
    ]),
    el('div', { className: 'designer-grid' }, [
      field('Study id', inputs.id, 'Recorded as study_id with every trial'),
      field('Title', inputs.title),
      el('fieldset', { className: 'designer-field designer-performers' }, [el('legend', { text: 'Performers' }), ...performerBoxes.map((b) => b.label)]),
      field('Dimensions', inputs.dimensions, "K' of the reconstructions, e.g. 3 or 1, 3"),
      field('Approach', inputs.approach),
      field('Sequences per participant', inputs.sequences, 'Empty: every performer × dimensions'),
      field('Repetitions of each sequence', inputs.repetitions, 'Sides are balanced over the repetitions'),
      field('Plays per trial', inputs.playsPerTrial),
      field('Randomisation seed', inputs.seed),
      el('div', { className: 'designer-field designer-checks' }, [
        check(inputs.practice, 'Practice trial'), check(inputs.attentionCheck, 'Attention check'),
        check(inputs.askWhatLookedAt, 'Ask what they looked at'), check(inputs.watchBeforeAnswer, 'Watch at least once before answering'),
      ]),
      field('Consent text', inputs.consentText, 'Plain text; a blank line starts a paragraph'),
      field('Instructions', inputs.instructionsText, 'Plain text; the number of rounds is added'),
      field('Answers go to', inputs.target, 'Participants are told "saved" only when it has received every answer'),
      field('POST endpoint', inputs.endpoint, 'Receives JSON Lines; must answer 2xx; keep one row per row_id'),
      field('DataPipe experiment id', inputs.experimentId),
      field('Completion URL', inputs.completionUrl, 'Participants go here after their answers are saved'),
      el('div', { className: 'designer-field designer-checks' }, [check(inputs.kioskEnabled, 'Kiosk mode')]),
      field('Kiosk idle timeout (s)', inputs.idleSeconds),
      field('Owner PIN', inputs.pin, '4 to 8 digits'),
    ]),
    errors, warnings,
    el('div', { className: 'designer-actions' }, [zip, jzip, save, open, copy, use, fileInput]),
    notes,
    field('Link to this study', link, 'Add Prolific’s ?PROLIFIC_PID={{%PROLIFIC_PID%}}&STUDY_ID={{%STUDY_ID%}}&SESSION_ID={{%SESSION_ID%}} before the #'),
  );
  root.addEventListener('input', validate);
  root.addEventListener('change', validate);
  container.replaceChildren(root);
  validate();
}
