// The study designer (owner view): performers, dimensions, approach, sequences, repetitions, seed, completion
// URL, POST endpoint, kiosk settings; every change checked against the schema with its messages shown; save and
// load the study as a JSON file, or carry it in a link.
import { downloadText } from '../export/download.js';
import { compactStudyConfig, describeConfigErrors, encodeStudyHash, parseStudyConfig, parseStudyJson } from './study-config.js';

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

const numberList = (text) => text.split(/[\s,]+/).filter(Boolean).map(Number);

/**
 * @param {HTMLElement} container
 * @param {{config: object, performers: {index: number, name: string}[], onUse: (config: object) => void}} options
 */
export function renderStudyDesigner(container, { config, performers, onUse }) {
  let current = structuredClone(config);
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
    completionUrl: el('input', { type: 'url', value: current.completionUrl, name: 'completionUrl', placeholder: 'https://app.prolific.com/submissions/complete?cc=…' }),
    postEndpoint: el('input', { type: 'url', value: current.postEndpoint, name: 'postEndpoint', placeholder: 'none: data stays in this browser' }),
    kioskEnabled: el('input', { type: 'checkbox', checked: current.kiosk.enabled, name: 'kioskEnabled' }),
    idleSeconds: el('input', { type: 'number', min: 10, value: current.kiosk.idleSeconds, name: 'idleSeconds' }),
    pin: el('input', { type: 'text', inputMode: 'numeric', value: current.kiosk.pin, name: 'pin' }),
  };
  inputs.approach.value = String(current.approach);
  const chosen = new Set(current.stimuli.performers ?? performers.map((p) => p.index));
  const performerBoxes = performers.map((p) => {
    const box = el('input', { type: 'checkbox', checked: chosen.has(p.index), value: String(p.index), name: 'performer' });
    return { p, box, label: el('label', { className: 'designer-check' }, [box, document.createTextNode(p.name)]) };
  });

  const errors = el('pre', { className: 'designer-errors', role: 'alert' });
  const link = el('input', { type: 'text', readOnly: true, className: 'designer-link', name: 'link' });
  const read = () => {
    const optionalInt = (input) => (input.value === '' ? undefined : Number(input.value));
    const selected = performerBoxes.filter((b) => b.box.checked).map((b) => b.p.index);
    const value = {
      ...current,
      id: inputs.id.value.trim(), title: inputs.title.value,
      stimuli: { ...current.stimuli, performers: selected.length === performers.length ? undefined : selected },
      dimensions: numberList(inputs.dimensions.value), approach: Number(inputs.approach.value),
      sequences: optionalInt(inputs.sequences), repetitions: optionalInt(inputs.repetitions), playsPerTrial: optionalInt(inputs.playsPerTrial),
      seed: optionalInt(inputs.seed), practice: inputs.practice.checked, attentionCheck: inputs.attentionCheck.checked,
      askWhatLookedAt: inputs.askWhatLookedAt.checked, completionUrl: inputs.completionUrl.value.trim(), postEndpoint: inputs.postEndpoint.value.trim(),
      kiosk: { enabled: inputs.kioskEnabled.checked, idleSeconds: optionalInt(inputs.idleSeconds), pin: inputs.pin.value.trim() },
    };
    if (!value.stimuli.performers) delete value.stimuli.performers;
    for (const k of Object.keys(value)) if (value[k] === undefined) delete value[k];
    return value;
  };
  const check = () => {
    const result = parseStudyConfig(read(), { performerCount: performers.length });
    errors.textContent = result.ok ? '' : describeConfigErrors(result.errors);
    for (const b of actionButtons) b.disabled = !result.ok;
    if (result.ok) {
      current = result.config;
      const url = new URL(location.href);
      url.search = current.kiosk.enabled ? '?kiosk=1' : '';
      url.hash = encodeStudyHash(current);
      link.value = url.href;
    } else link.value = '';
    return result.ok;
  };
  const load = (text, name) => {
    const result = parseStudyJson(text, { performerCount: performers.length });
    if (!result.ok) {
      errors.textContent = `${name}:\n${describeConfigErrors(result.errors)}`;
      return;
    }
    renderStudyDesigner(container, { config: result.config, performers, onUse });
  };

  const fileInput = el('input', { type: 'file', accept: '.json,application/json', hidden: true, name: 'study-file' });
  fileInput.addEventListener('change', async () => {
    const file = fileInput.files[0];
    if (file) load(await file.text(), file.name);
  });
  const save = el('button', { type: 'button', text: 'Save study file' });
  save.addEventListener('click', () => check() && downloadText(`${JSON.stringify(compactStudyConfig(current), null, 2)}\n`, `${current.id}.study.json`, 'application/json'));
  const open = el('button', { type: 'button', text: 'Load study file…' });
  open.addEventListener('click', () => fileInput.click());
  const copy = el('button', { type: 'button', text: 'Copy link' });
  copy.addEventListener('click', () => check() && navigator.clipboard?.writeText(link.value).catch(() => link.select()));
  const use = el('button', { type: 'button', text: 'Use this study on this device', className: 'study-primary' });
  use.addEventListener('click', () => check() && onUse(current));
  const actionButtons = [save, copy, use];

  const root = el('form', { className: 'designer' });
  root.addEventListener('submit', (event) => event.preventDefault());
  root.append(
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
        el('label', { className: 'designer-check' }, [inputs.practice, document.createTextNode('Practice trial')]),
        el('label', { className: 'designer-check' }, [inputs.attentionCheck, document.createTextNode('Attention check')]),
        el('label', { className: 'designer-check' }, [inputs.askWhatLookedAt, document.createTextNode('Ask what they looked at')]),
      ]),
      field('Completion URL', inputs.completionUrl, 'Participants go here after their data is saved'),
      field('POST endpoint (optional)', inputs.postEndpoint, "Must be on this app's origin (the page's CSP)"),
      el('div', { className: 'designer-field designer-checks' }, [
        el('label', { className: 'designer-check' }, [inputs.kioskEnabled, document.createTextNode('Kiosk mode')])]),
      field('Kiosk idle timeout (s)', inputs.idleSeconds),
      field('Owner PIN', inputs.pin, '4 to 8 digits'),
    ]),
    errors,
    el('div', { className: 'designer-actions' }, [save, open, copy, use, fileInput]),
    field('Link to this study', link, 'Add Prolific’s ?PROLIFIC_PID={{%PROLIFIC_PID%}}&STUDY_ID={{%STUDY_ID%}}&SESSION_ID={{%SESSION_ID%}} before the #'),
  );
  root.addEventListener('input', check);
  root.addEventListener('change', check);
  container.replaceChildren(root);
  check();
}
